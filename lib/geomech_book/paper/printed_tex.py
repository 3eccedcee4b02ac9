r"""The paper's tagged displays as typeset in the article, one LaTeX string per tag.

Copied from the article's LaTeX source (the published markdown with MathJax), typos,
garbled symbols and alignment marks (``&``, ``\\``) included, so that a reader holding the
PDF can match each record of :mod:`geomech_book.paper` with what is printed. Only the
``\tag{..}`` itself and the trailing punctuation are dropped. Render a string inside an
``aligned`` environment (see :attr:`geomech_book.paper.PrintedEquation.typeset`).

Nothing here is read by a comparison: the sympy transcriptions in the section modules are
what the errata engine checks.
"""

#: Tag (e.g. ``"(58)"``) -> the LaTeX of that display, as printed.
AS_PRINTED = {
    "(1)": r"""\forall P \in \mathcal{Q} \exists \mathcal{U} \subset \mathcal{Q} \text { such that } P \in \mathcal{U}""",
    "(2)": r"""\text { and, } \exists \text { continuously } \phi: \mathcal{U} \rightarrow \mathbb{R}^{n} \text { such that } \mathcal{U} \longleftrightarrow \phi(\mathcal{U}) \text { is uniquely, }""",
    "(3)": r"""\phi(P \in \mathcal{U}) \equiv\left(x^{1}, \ldots, x^{n}\right) \in \mathbb{R}^{n}""",
    "(4)": r"""(\forall x, y, z \in \mathcal{A})((x \triangle y) \triangle z=x \triangle(y \triangle z))""",
    "(5)": r"""(\forall x, y \in \mathcal{A})((x \triangle y)=(y \triangle x))""",
    "(6)": r"""x, y \in \mathcal{G}, x \circ y=z \in \mathcal{G}""",
    "(7)": r"""(\forall x, y, z \in \mathcal{G})((x \circ y) \circ z=x \circ(y \circ z))""",
    "(8)": r"""(\forall x \in \mathcal{G})((x \circ e)=(e \circ x)=x)""",
    "(9)": r"""\left(x \circ x^{-1}\right)=\left(x^{-1} \circ x\right)=e""",
    "(10)": r"""\mathcal{R} \in \mathcal{S O}(2)=\left[\begin{array}{cc}
\cos \theta & -\sin \theta \\
\sin \theta & \cos \theta
\end{array}\right]""",
    "(11)": r"""g(x, y, \theta)=\left[\begin{array}{ccc}
\cos \theta & -\sin \theta & x \\
\sin \theta & \cos \theta & y \\
0 & 0 & 1
\end{array}\right], h(u, v, \beta)=\left[\begin{array}{ccc}
\cos \theta \beta & -\sin \theta \beta & u \\
\sin \theta \beta & \cos \theta \beta & v \\
0 & 0 & 1
\end{array}\right]""",
    "(12)": r"""h g=\left[\begin{array}{ccc}
\cos \theta \beta & -\sin \theta \beta & u \\
\sin \theta \beta & \cos \theta \beta & v \\
0 & 0 & 1
\end{array}\right]\left[\begin{array}{ccc}
\cos \theta & -\sin \theta & x \\
\sin \theta & \cos \theta & y \\
0 & 0 & 1
\end{array}\right]""",
    "(13)": r"""h g=\left[\begin{array}{ccc}
\cos \theta(\theta+\beta) & -\sin \theta(\theta+\beta) & x \cos \theta \beta-y \sin \theta \beta+u \\
\sin \theta(\theta+\beta) & \cos \theta(\theta+\beta) & x \sin \theta \beta+y \cos \theta \beta+v \\
0 & 0 & 1
\end{array}\right]""",
    "(14)": r"""[x \cos \theta \beta-y \sin \theta \beta+u, \quad x \sin \theta \beta+y \cos \theta \beta+v, \quad(\theta+\beta)]""",
    "(15)": r"""g h=\left[\begin{array}{ccc}
\cos \theta & -\sin \theta & x \\
\sin \theta & \cos \theta & y \\
0 & 0 & 1
\end{array}\right]\left[\begin{array}{ccc}
\cos \theta \beta & -\sin \theta \beta & u \\
\sin \theta \beta & \cos \theta \beta & v \\
0 & 0 & 1
\end{array}\right]""",
    "(16)": r"""g h=\left[\begin{array}{ccc}
\cos \theta(\theta+\beta) & -\sin \theta(\theta+\beta) & x+u \cos \theta-v \sin \theta \\
\sin \theta(\theta+\beta) & \cos \theta(\theta+\beta) & y+u \sin \theta+v \cos \theta \\
0 & 0 & 1
\end{array}\right]""",
    "(17)": r"""[x+u \cos \theta-v \sin \theta, \quad y+u \sin \theta+v \cos \theta, \quad(\theta+\beta)]""",
    "(18)": r"""{\left[\begin{array}{lll}
\varnothing & p_{x} \\
0 & 0 & p_{y} \\
1
\end{array}\right] } & =\left[\begin{array}{ccc}
\cos \theta & -\sin \theta & x \\
\sin \theta & \cos \theta & y \\
0 & 0 & 1
\end{array}\right]\left[\begin{array}{cc}
\varnothing & p_{x}^{b} \\
0 & p_{y}^{b} \\
0 & 1
\end{array}\right]""",
    "(19)": r"""{\left[\begin{array}{c}
p_{x} \\
p_{y} \\
1
\end{array}\right] } & =\left[\begin{array}{ccc}
\cos \theta & -\sin \theta & x \\
\sin \theta & \cos \theta & y \\
0 & 0 & 1
\end{array}\right]\left[\begin{array}{c}
p_{x}^{b} \\
p_{y}^{b} \\
1
\end{array}\right]""",
    "(20)": r"""g \circ g^{-1}=\left[\begin{array}{ccc}
\cos \theta & -\sin \theta & x_{1} \\
\sin \theta & \cos \theta & y_{1} \\
0 & 0 & 1
\end{array}\right] \circ\left[\begin{array}{ccc}
\cos \theta & \sin \theta & -x_{1} \cos \theta-y_{1} \sin \theta \\
-\sin \theta & \cos \theta & x_{1} \sin \theta-y_{1} \cos \theta \\
0 & 0 & 1
\end{array}\right]""",
    "(21)": r"""g \circ g^{-1}=\left[\begin{array}{lll}
1 & 0 & 0 \\
0 & 1 & 0 \\
0 & 0 & 1
\end{array}\right]""",
    "(22)": r"""T_{g} L_{h}: T_{g} G \longrightarrow T_{h g} G""",
    "(23)": r"""T_{g} R_{h}: T_{g} G \longrightarrow T_{g h} G""",
    "(24)": r"""T_{g} L_{h}=\frac{\partial\left(L_{h} g\right)}{\partial g}""",
    "(25)": r"""T_{g} R_{h}=\frac{\partial\left(R_{h} g\right)}{\partial g}""",
    "(26)": r"""\frac{\partial\left(L_{h} g\right)}{\partial g}=\frac{\partial\left(R_{h} g\right)}{\partial g}=\frac{\partial\left(\left[h_{1}, h_{2}\right]+\left[g_{1}, g_{2}\right]\right)}{\partial\left[g_{1}, g_{2}\right]}=\left[\begin{array}{cc}
\frac{\partial\left(h_{1}+g_{1}\right)}{\partial g_{1}} & \frac{\partial\left(h_{1}+g_{1}\right)}{\partial g_{2}} \\
\frac{\partial\left(h_{2}+g_{2}\right)}{\partial g_{1}} & \frac{\partial\left(h_{2}+g_{2}\right)}{\partial g_{2}}
\end{array}\right]""",
    "(27)": r"""t \rightarrow g(t)=\left[\begin{array}{ccc}
\cos \theta & -\sin \theta & \mathrm{x}(\mathrm{t}) \\
\sin \theta & \cos \theta & \mathrm{y}(\mathrm{t}) \\
0 & 0 & 1
\end{array}\right]""",
    "(28)": r"""g_{\delta}=g^{-1}(t) g(t+\delta t)""",
    "(29)": r"""\xi=\lim _{\delta t \rightarrow 0} \frac{g_{\delta}-\boldsymbol{e}}{\delta_{t}}""",
    "(30)": r"""\xi & =\lim _{\delta t \rightarrow 0} \frac{g_{\delta}-\boldsymbol{e}}{\delta_{t}}=\lim _{\delta t \rightarrow 0} \frac{g^{-1}(t) g(t+\delta t)-g^{-1} g_{\delta}}{\delta_{t}}=""",
    "(31)": r"""& =g^{-1}(t) \lim _{\delta t \rightarrow 0} \frac{g(t+\delta t)-g_{\delta}}{\delta_{t}}=g^{-1}(t) \dot{g}(t)=\vec{\xi}""",
    "(32)": r"""\xi & =\lim _{\delta t \rightarrow 0} \frac{g_{\delta}-\boldsymbol{e}}{\delta_{t}}=\lim _{\delta t \rightarrow 0} \frac{g(t+\delta t) g^{-1}(t)-g_{\delta} g^{-1}(t)}{\delta_{t}}=""",
    "(33)": r"""& =\lim _{\delta t \rightarrow 0} \frac{g(t+\delta t)-g_{\delta}}{\delta_{t}} g^{-1}(t)=\dot{g}(t) g^{-1}(t)=\overleftarrow{\xi}""",
    "(34)": r"""\left.\boldsymbol{g}_{\delta}=\boldsymbol{e}+\sum_{i} \frac{\partial g}{\partial g^{i}} \right\rvert\, \boldsymbol{q}_{\delta}^{i}""",
    "(35)": r"""\xi=\left.\sum_{i} \frac{\partial g}{\partial g^{i}}\right|_{e}\left(\lim _{\delta t \rightarrow 0} \frac{q_{\delta}^{i}}{\delta_{t}}\right)=\sum_{i} \frac{\partial g}{\partial g^{i}}""",
    "(36)": r"""& \xi^{s}=\dot{g}(t) g^{-1}(t)""",
    "(37)": r"""& \xi^{b}=g^{-1}(t) \dot{g}(t)""",
    "(38)": r"""& \dot{g}(t)=\xi^{s} g(t)""",
    "(39)": r"""& \dot{g}(t)=g(t) \xi^{b}""",
    "(40)": r"""& \dot{g}(t)=\xi g(t)""",
    "(41)": r"""& g(t)=e^{\xi t} g 0""",
    "(42)": r"""& g(t)=\exp \left(\xi^{s} t\right) g(0)""",
    "(43)": r"""& g(t)=g(0) \exp \left(\xi^{b} t\right)""",
    "(44)": r"""g(t)=\exp (\xi t)=I+\xi t+\frac{\xi^{2}}{2!} t^{2}+\frac{\xi^{3}}{3!} t^{3}+""",
    "(45)": r"""x(t)=\left(\cos \xi_{\theta} t-1\right) \frac{\xi_{y}}{\xi_{\theta}}+\frac{\xi_{x}}{\xi_{\theta}} \sin \xi_{\theta} t""",
    "(46)": r"""y(t)=\left(\sin \xi_{\theta} t\right) \frac{\xi_{y}}{\xi_{\theta}}+\frac{\xi_{x}}{\xi_{\theta}}\left(1-\cos \xi_{\theta} t\right)""",
    "(47)": r"""\theta(t)=\xi_{\theta} t""",
    "(48)": r"""\exp : \operatorname{se}(2) \rightarrow \mathcal{S} E(2)""",
    "(49)": r"""\xi \rightarrow \exp (\xi)==e^{\xi}""",
    "(50)": r"""& T_{g} L_{h}=\frac{\partial(h g)}{\partial g}= {\left[\begin{array}{ccc}
\frac{\partial(x \cos \beta-y \sin \beta+u)}{\partial x} & \frac{\partial(x \cos \beta-y \sin \beta+u)}{\partial y} & \frac{\partial(x \cos \beta-y \sin \beta+u)}{\partial \theta} \\
\frac{\partial(x \sin \beta+y \cos \beta+v)}{\partial x} & \frac{\partial(x \sin \beta+y \cos \beta+v)}{\partial y} & \frac{\partial(x \sin \beta+y \cos \beta+v)}{\partial \theta} \\
\frac{\partial(\theta+\beta)}{\partial x} & \frac{\partial(\theta+\beta)}{\partial y} & \frac{\partial(\theta+\beta)}{\partial \theta}
\end{array}\right], }""",
    "(51)": r"""& T_{g} L_{h}=\frac{\partial(h g)}{\partial g}=\left[\begin{array}{ccc}
\cos \theta \beta & -\sin \theta \beta & 0 \\
\sin \theta \beta & \cos \theta \beta & 0 \\
0 & 0 & 1
\end{array}\right]""",
    "(52)": r"""\dot{g}=g \xi^{b} \Rightarrow \xi^{b}=g^{-1} \dot{g}""",
    "(53)": r"""(\dot{h g})=h g \xi^{b} \Rightarrow \xi^{b}(h g)^{-1}(h \dot{g})""",
    "(54)": r"""(h g)^{-1}(\dot{h g})=g^{-1} \dot{g}""",
    "(55)": r"""(\dot{h g})=\left[(h g) g^{-1}\right] \dot{g}""",
    "(56)": r"""(h g) g^{-1}=\left[\begin{array}{ccc}
\cos \beta & -\sin \beta & \mathrm{u} \\
\sin \beta & \cos \beta & \mathrm{v} \\
0 & 0 & 1
\end{array}\right]""",
    "(57)": r"""(\dot{h g})=\left[(h g) g^{-1}\right] \dot{g}=\left[\begin{array}{ccc}
\cos \beta & -\sin \beta & \mathrm{u} \\
\sin \beta & \cos \beta & \mathrm{v} \\
0 & 0 & 1
\end{array}\right]\left[\begin{array}{ccc}
-\dot{\theta} \sin \theta & -\dot{\theta} \cos \theta & \dot{x} \\
\dot{\theta} \cos \theta & -\dot{\theta} \sin \theta & \dot{y} \\
0 & 0 & 0
\end{array}\right]""",
    "(58)": r"""& {\left[(h g) g^{-1}\right] \dot{g}=} \\
& =\left[\begin{array}{ccc}
-\dot{\theta} \cos \beta \sin \theta-\dot{\theta} \sin \beta \cos \theta & -\dot{\theta} \cos \theta \beta \cos \theta+\dot{\theta} \sin \theta \beta \sin \theta & -\dot{x} \cos \theta \beta-\dot{y} \sin \beta \\
-\dot{\theta} \sin \beta \sin \theta+\dot{\theta} \cos \beta \cos \theta & -\dot{\theta} \sin \beta \cos \theta-\dot{\theta} \cos \beta \sin \theta & \dot{x} \sin \beta+\dot{y} \cos \beta \\
0 & 0 & 0
\end{array}\right]""",
    "(59)": r"""& (h \dot{g})=\left[(h g) g^{-1}\right] \dot{g}=\left[\begin{array}{ccc}
-\dot{\theta} \sin (\theta-\beta) & -\dot{\theta} \cos (\theta-\beta) & -\dot{x} \cos \beta-\dot{y} \sin \beta \\
\dot{\theta} \cos (\theta-\beta) & -\dot{\theta} \sin (\theta-\beta) & \dot{x} \sin \beta+\dot{y} \cos \beta \\
0 & 0 & 1
\end{array}\right]""",
    "(60)": r"""(\dot{h g})_{\dot{x}}=-\dot{x} \cos \theta \beta-\dot{y} \sin \beta""",
    "(61)": r"""(\dot{h g})_{\dot{y}}=\dot{x} \sin \theta \beta+\dot{y} \cos \beta""",
    "(62)": r"""(\dot{h g})_{\dot{\theta}}=1""",
    "(63)": r"""\left[\begin{array}{c}
(\dot{h g})_{\dot{x}} \\
(\dot{h g})_{\dot{y}} \\
(\dot{h g})_{\dot{\theta}}
\end{array}\right]=\left[\begin{array}{ccc}
\cos \beta & -\sin \beta & 0 \\
\sin \beta & \cos \beta & 0 \\
0 & 0 & 1
\end{array}\right]\left[\begin{array}{c}
\dot{x} \\
\dot{y} \\
\dot{\theta}
\end{array}\right]""",
    "(64)": r"""(\dot{h g})=T_{g} L_{h} \dot{g}""",
    "(65)": r"""\xi=T_{g} L_{g-1} \dot{g}""",
    "(66)": r"""\dot{g}=\left(T_{g} L_{g^{-1}}\right)^{-1} \xi=T_{e} L_{g} \xi""",
    "(67)": r"""\dot{g}=\xi^{s} g \Rightarrow \xi^{s}=\dot{g} g^{-1}""",
    "(68)": r"""(\dot{g h})=\xi^{s} g h \Rightarrow \xi^{s}=(g h)(g \dot{g})^{-1}""",
    "(69)": r"""(\dot{g h})(g h)^{-1}=\dot{g} g^{-1}""",
    "(70)": r"""(\dot{g h})=\dot{g}\left[g^{-1}(g h)\right]""",
    "(73)": r"""(\dot{g h})=\left[\begin{array}{ccc}
-\dot{\theta} \sin (\theta+\beta) & -\dot{\theta} \cos (\theta+\beta) & \dot{x}-(u \sin \theta+v \cos \theta) \dot{\theta} \\
\dot{\theta} \cos (\theta+\beta) & -\dot{\theta} \sin (\theta+\beta) & \dot{y}+(u \cos \theta-v \sin \theta) \dot{\theta} \\
0 & 0 & 1
\end{array}\right]""",
    "(74)": r"""(\dot{g h})_{\dot{x}}=\dot{x}-(u \sin \theta+v \cos \theta) \dot{\theta}""",
    "(75)": r"""(g \dot{h})_{\dot{y}}=\dot{y}+(u \cos \theta-v \sin \theta) \dot{\theta}""",
    "(76)": r"""(g \dot{h})_{\dot{\theta}}=1""",
    "(77)": r"""{\left[\begin{array}{c}
(\dot{g h})_{\dot{x}} \\
(\dot{g h})_{\dot{y}} \\
(\dot{g h})_{\dot{\theta}}
\end{array}\right]=\left[\begin{array}{ccc}
1 & 0 & \dot{x}-(u \sin \theta-v \cos \theta) \dot{\theta} \\
0 & 1 & \dot{y}-(u \cos \theta-v \sin \theta) \dot{\theta} \\
0 & 0 & 1
\end{array}\right]\left[\begin{array}{c}
\dot{x} \\
\dot{y} \\
\dot{\theta}
\end{array}\right],}""",
    "(78)": r"""T_{g} R_{h}=\left[\begin{array}{ccc}
1 & 0 & \dot{x}-(u \sin \theta+v \cos \theta) \dot{\theta} \\
0 & 1 & \dot{y}+(u \cos \theta-v \sin \theta) \dot{\theta} \\
0 & 0 & 1
\end{array}\right]""",
    "(79)": r"""(\dot{g h})=T_{g} R_{h} \dot{g}""",
    "(80)": r"""\tilde{\mathcal{S}}^{S}=T_{g} R_{g^{-1}} \dot{g}""",
    "(81)": r"""\dot{g}=\left(T_{g} R_{g^{-1}}\right)^{-1} \xi^{s}=T_{e} R_{g} \xi^{s}""",
    "(82)": r"""(\dot{g h})=\left[\begin{array}{ccc}
1 & 0 & -(u \sin \theta+v \cos \theta) \\
0 & 1 & u \cos \theta-v \sin \theta \\
0 & 0 & 1
\end{array}\right] \dot{g}""",
    "(83)": r"""& T_{g} R_{h}=\frac{\partial(g h)}{\partial g}= \\
& =\left[\begin{array}{ccc}
\frac{\partial(x+u \cos \theta-v \sin \theta)}{\partial x} & \frac{\partial(x+u \cos \theta-v \sin \theta)}{\partial y} & \frac{\partial(x+u \cos \theta-v \sin \theta)}{\partial \theta} \\
\frac{\partial(y+u \sin \theta+v \cos \theta)}{\partial x} & \frac{\partial(y+u \sin \theta+v \cos \theta)}{\partial y} & \frac{\partial(y+u \sin \theta+v \cos \theta)}{\partial \theta} \\
\frac{\partial(\theta+\beta)}{\partial x} & \frac{\partial(\theta+\beta)}{\partial y} & \frac{\partial(\theta+\beta)}{\partial \theta}
\end{array}\right]""",
    "(84)": r"""& T_{g} R_{h}=\left[\begin{array}{ccc}
1 & 0 & -(u \sin \theta+v \cos \theta) \\
0 & 1 & u \cos \theta-v \sin \theta \\
0 & 0 & 1
\end{array}\right]""",
    "(85)": r"""\xi^{\mathcal{S}}=T_{g} R_{g^{-1}} \dot{g}""",
    "(86)": r"""\dot{g}=\left(T_{g} R_{g^{-1}}\right)^{-1} \xi^{s}=T_{e} R_{g} \xi^{\mathcal{S}}""",
    "(87)": r"""\xi^{s}=\overbrace{\left(T_{g} R_{g^{-1}}\right)\left(T_{e} L_{g}\right)}^{A d_{g}} \xi""",
    "(88)": r"""\xi^{b}=\overbrace{\left(T_{g} L_{g^{-1}}\right)\left(T_{e} R_{g}\right)}^{A d_{g}^{-1}} \xi^{s}""",
    "(89)": r"""g \xi^{b}=\xi^{s} g""",
    "(90)": r"""\tilde{\xi}^{b}=g^{-1} \tilde{\xi}^{s} g""",
    "(91)": r"""\left[\begin{array}{l}
\xi_{1}^{b} \\
z_{2}^{b} \\
\xi_{3}^{b}
\end{array}\right]=\left[\begin{array}{ccc}
\cos \theta & \sin \theta & x \cos \theta-y \sin \theta \\
-\sin \theta & \cos \theta & x \sin \theta+\cos \theta \\
0 & 0 & 1
\end{array}\right]\left[\begin{array}{l}
\xi_{1}^{s} \\
\xi_{2}^{s} \\
z_{3}^{s}
\end{array}\right]""",
    "(92)": r"""\xi^{s}=g \xi^{b} g^{-1}""",
    "(93)": r"""\left[\begin{array}{l}
\xi_{1}^{s} \\
\tilde{\zeta}_{2}^{s} \\
\xi_{3}^{s}
\end{array}\right]=\left[\begin{array}{ccc}
\cos \theta & -\sin \theta & y \\
\sin \theta & \cos \theta & -x \\
0 & 0 & 1
\end{array}\right]\left[\begin{array}{l}
\xi_{1}^{b} \\
z_{2}^{b} \\
\xi_{3}^{b}
\end{array}\right]""",
    "(94)": r"""A d_{g}=\left(\begin{array}{ccc}
\cos \theta & -\sin \theta & \mathrm{y} \\
\sin \theta & \cos \theta & -\mathrm{x} \\
0 & 0 & 1
\end{array}\right)""",
    "(95)": r"""\tilde{\xi}^{s}= \\
\overbrace{\left[\begin{array}{ccc}
1 & 0 & y \\
0 & 1 & -x \\
0 & 0 & 1
\end{array}\right] \underbrace{\left[\begin{array}{ccc}
\cos \theta & -\sin \theta & 0 \\
\sin \theta & \cos \theta & 0 \\
0 & 0 & 1
\end{array}\right]}_{\dot{g}} \underbrace{\left[\begin{array}{l}
\xi_{x} \\
\xi_{y} \\
\xi_{\theta}
\end{array}\right]}_{\mathcal{F}_{g} R_{g}-1},}^{T_{e} L_{g}}, \\
\xi^{s}=\overbrace{\left[\begin{array}{ccc}
\cos \theta & -\sin \theta & y \\
\sin \theta & \cos \theta & -x \\
0 & 0 & 1
\end{array}\right]}^{A d_{g}}\left[\begin{array}{l}
\xi_{x} \\
\xi_{y} \\
\xi_{\theta}
\end{array}\right]""",
    "(97)": r"""& \xi=\overbrace{\left[\begin{array}{ccc}
\cos \theta & \sin \theta & 0 \\
-\sin \theta & \cos \theta & 0 \\
0 & 0 & 1
\end{array}\right] \underbrace{\left[\begin{array}{ccc}
1 & 0 & -y \\
0 & 1 & x \\
0 & 0 & 1
\end{array}\right]}_{\dot{g}}{T_{g} L_{g}-1}_{T_{e} R_{g}}^{\left[\begin{array}{c}
\tilde{\zeta}_{x}^{S} \\
\tilde{\zeta}_{y}^{s} \\
\tilde{\zeta}_{\theta}^{s}
\end{array}\right]},}""",
    "(98)": r"""& \xi=\overbrace{\left[\begin{array}{ccc}
\cos \theta & \sin \theta & x \sin \theta \theta-y \cos \theta \\
-\sin \theta & \cos \theta & x \cos \theta+y \sin \theta \\
0 & 0 & 1
\end{array}\right]}^{\mathrm{Ad}_{g}^{-1}}\left[\begin{array}{c}
\tilde{\xi}_{x}^{s} \\
\xi_{y}^{s} \\
\tau_{\theta}^{s}
\end{array}\right]""",
    "(99)": r"""Q=G \times M=S E(2) \times(S \times S)""",
    "(100)": r"""g_{2}=\left[\begin{array}{ccc}
\cos \theta & -\sin \theta & x \\
\sin \theta & \cos \theta & y \\
0 & 0 & 1
\end{array}\right]""",
    "(101)": r"""h_{2 g_{2}}=g_{2}\left[\begin{array}{lll}
1 & 0 & \frac{L}{2} \\
0 & 1 & 0 \\
0 & 0 & 1
\end{array}\right]""",
    "(102)": r"""h_{2 g_{2}}=\left[\begin{array}{ccc}
\cos \theta & -\sin \theta & x \\
\sin \theta & \cos \theta & y \\
0 & 0 & 1
\end{array}\right]\left[\begin{array}{lll}
1 & 0 & \frac{L}{2} \\
0 & 1 & 0 \\
0 & 0 & 1
\end{array}\right]=\left[\begin{array}{ccc}
\cos \theta & -\sin \theta & x+\frac{L}{2} \cos \theta \\
\sin \theta & \cos \theta & y+\frac{L}{2} \sin \theta \\
0 & 0 & 1
\end{array}\right]""",
    "(103)": r"""h_{1 g_{2}}=h_{2 g_{2}} \cdot f_{1 h_{2}} \cdot g_{1 f_{1}} h_{1 g_{1}}""",
    "(104)": r"""h_{1 g_{2}}=\left[\begin{array}{ccc}
\cos \left(\theta+\alpha_{1}\right) & -\sin \left(\theta+\alpha_{1}\right) & x+L \cos \left(\theta+\alpha_{1}\right)+\frac{L}{2} \cos \theta \\
\sin \theta\left(\theta+\alpha_{1}\right) & \cos \theta\left(\theta+\alpha_{1}\right) & y+L \sin \left(\theta+\alpha_{1}\right)+\frac{L}{2} \sin \theta \\
0 & 0 & 1
\end{array}\right]""",
    "(105)": r"""f_{2 g_{2}}=g_{2}\left[\begin{array}{ccc}
1 & 0 & -\frac{L}{2} \\
0 & 1 & 0 \\
0 & 0 & 1
\end{array}\right]=\left[\begin{array}{ccc}
\cos \theta & -\sin \theta & x-\frac{L}{2} \cos \theta \\
\sin \theta & \cos \theta & y-\frac{L}{2} \sin \theta \\
0 & 0 & 1
\end{array}\right]""",
    "(106)": r"""f_{3 g_{2}}=f_{2 g_{2}} \cdot h_{3 f_{2}} \cdot g_{3 h_{3}} f_{3 g_{3}}""",
    "(107)": r"""f_{3 g_{2}}=\left[\begin{array}{ccc}
\cos \left(\alpha_{2}-\theta\right) & \sin \left(\alpha_{2}-\theta\right) & x-L \cos \left(\alpha_{2}-\theta\right)-\frac{L}{2} \cos \theta \\
-\sin \left(\alpha_{2}-\theta\right) & \cos \left(\alpha_{2}-\theta\right) & y+L \sin \left(\alpha_{2}-\theta\right)-\frac{L}{2} \sin \theta \\
0 & 0 & 1
\end{array}\right]""",
    "(108)": r"""\xi_{g_{2}}=\overbrace{\left[\begin{array}{lllll}
1 & 0 & 0 & 0 & 0 \\
0 & 1 & 0 & 0 & 0 \\
0 & 0 & 1 & 0 & 0
\end{array}\right]}^{J_{g_{2}}^{b}}\left[\begin{array}{c}
\xi^{x} \\
\xi^{y} \\
\tilde{\zeta}^{\theta} \\
\dot{\alpha}_{1} \\
\dot{\alpha}_{2}
\end{array}\right]=\left[\begin{array}{ll}
I^{3 \times 3} & \mathbf{0}^{3 \times 2}
\end{array}\right]\left[\begin{array}{l}
\tilde{\zeta} \\
\dot{r}
\end{array}\right]""",
    "(109)": r"""\xi_{h_{2}}=A d_{h 2, g_{2}}^{-1} \xi_{g_{2}}=\left[\begin{array}{ccc}
\cos \theta & \sin \theta & x \sin \theta-y \cos \theta \\
-\sin \theta & \cos \theta & x \cos \theta+y \sin \theta \\
0 & 0 & 1
\end{array}\right] \xi_{g_{2}}=\left[\begin{array}{lll}
1 & 0 & 0 \\
0 & 1 & \frac{L}{2} \\
0 & 0 & 1
\end{array}\right]\left[\begin{array}{l}
\xi^{x} \\
\xi^{y} \\
\xi^{\theta}
\end{array}\right]""",
    "(110)": r"""\xi_{h_{2}}=\left[\begin{array}{c}
\xi^{x} \\
\xi^{y}+\xi^{\theta} \frac{L}{2} \\
\xi^{\theta}
\end{array}\right]""",
    "(111)": r"""\xi_{h_{1}}=A d_{h 1, g_{1}}^{-1} \xi_{g_{1}}=\left[\begin{array}{lll}
1 & 0 & 0 \\
0 & 1 & \frac{L}{2} \\
0 & 0 & 1
\end{array}\right]\left[\begin{array}{c}
\xi^{x} \cos \alpha_{1}+\left(\xi^{y}+\xi^{\theta} \frac{L}{2}\right) \sin \alpha_{1} \\
-\xi^{x} \sin \alpha_{1}+\frac{L}{2}\left(\xi^{\theta}+\dot{\alpha}_{1}\right)+\left(\xi^{y}+\xi^{\theta} \frac{L}{2}\right) \cos \alpha_{1} \\
\xi^{\theta}+\dot{\alpha}_{1}
\end{array}\right]""",
    "(112)": r"""\xi_{h_{1}}=\left[\begin{array}{c}
\xi^{x} \cos \alpha_{1}+\left(\xi^{y}+\xi^{\theta} \frac{L}{2}\right) \sin \alpha_{1} \\
-\xi^{x} \sin \alpha_{1}+\mathrm{L}\left(\xi^{\theta}+\dot{\alpha}_{1}\right)+\left(\xi^{y}+\xi^{\theta} \frac{L}{2}\right) \\
\xi^{\theta}+\dot{\alpha}_{1}
\end{array}\right]""",
    "(113)": r"""\xi_{f_{2}}=A d_{f 2, g_{2}}^{-1} \xi_{g_{2}}=\left[\begin{array}{ccc}
1 & 0 & 0 \\
0 & 1 & -\frac{L}{2} \\
0 & 0 & 1
\end{array}\right]\left[\begin{array}{l}
\xi^{x} \\
\xi^{y} \\
\xi^{\theta}
\end{array}\right]=\left[\begin{array}{c}
\xi^{x} \\
\xi^{y}-\xi^{\theta} \frac{L}{2} \\
\xi^{\theta}
\end{array}\right]""",
    "(114)": r"""\xi_{f_{3}}=\left[\begin{array}{c}
\xi^{x} \cos \alpha_{2}-\left(\xi^{y}-\xi^{\theta} \frac{L}{2}\right) \sin \alpha_{2} \\
\xi^{x} \sin \alpha_{2}-L\left(\xi^{\theta}-\dot{\alpha}_{2}\right)+\left(\xi^{y}-\xi^{\theta} \frac{L}{2}\right)^{\cos \alpha_{2}} \\
\xi^{\theta}-\dot{\alpha}_{2}
\end{array}\right]""",
    "(115)": r"""\xi_{g_{1}}=\overbrace{\left[\begin{array}{ccccc}
\cos \alpha_{1} & \sin \alpha_{1} & \frac{L}{2} \sin \alpha_{1} & 0 & 0 \\
-\sin \alpha_{1} & \cos \alpha_{1} & \frac{L}{2}\left(1+\cos \alpha_{1}\right) & \frac{L}{2} & 0 \\
0 & 0 & 1 & 1 & 0
\end{array}\right]}^{J_{g_{1}}^{b}}\left[\begin{array}{c}
\xi^{x} \\
\xi^{y} \\
\xi^{\theta} \\
\dot{\alpha}_{1} \\
\dot{\alpha}_{2}
\end{array}\right]""",
    "(116)": r"""\xi_{g_{2}}=\overbrace{\left[\begin{array}{lllll}
1 & 0 & 0 & 0 & 0 \\
0 & 1 & 0 & 0 & 0 \\
0 & 0 & 1 & 0 & 0
\end{array}\right]}^{J_{g_{2}}^{b}}\left[\begin{array}{c}
\xi^{x} \\
\xi^{y} \\
\xi^{\theta} \\
\dot{\zeta}_{1} \\
\dot{\alpha}_{2}
\end{array}\right]""",
    "(117)": r"""\xi_{g_{3}}=\overbrace{\left[\begin{array}{ccccc}
\cos \alpha_{2} & -\sin \alpha_{2} & J_{J_{3}}^{b} & \frac{L}{2} \sin \alpha_{2} & 0 \\
\sin \alpha_{2} & \cos \alpha_{2} & -\frac{L}{2}\left(1+\cos \alpha_{2}\right) & 0 & \frac{L}{2} \\
0 & 0 & 1 & 0 & 1
\end{array}\right]}^{\left[\begin{array}{c}
\frac{L}{2} \\
0
\end{array}\right]}\left[\begin{array}{c}
\xi^{x} \\
\xi^{y} \\
\xi^{\theta} \\
\dot{\alpha}_{1} \\
\dot{\alpha}_{2}
\end{array}\right]""",
    "(118)": r"""\left[\begin{array}{l}
0 \\
0 \\
0
\end{array}\right]=\left[\begin{array}{ccccc}
-\sin \alpha_{1} & \cos \alpha_{1} & \frac{L}{2}\left(1+\cos \alpha_{1}\right) & \frac{L}{2} & 0 \\
0 & 1 & 0 & 0 & 0 \\
\sin \alpha_{2} & \cos \alpha_{2} & -\frac{L}{2}\left(1+\cos \alpha_{2}\right) & 0 & \frac{L}{2}
\end{array}\right]\left[\begin{array}{c}
\xi^{x} \\
\xi^{y} \\
\xi^{\theta} \\
\dot{\alpha}_{1} \\
\dot{\alpha}_{2}
\end{array}\right]""",
    "(119)": r"""\xi=\underbrace{\frac{1}{D}\left[\begin{array}{cc}
\frac{L}{2}\left(\cos \alpha_{2}+1\right) & \frac{L}{2}\left(\cos \alpha_{1}+1\right) \\
0 & 0 \\
\sin \alpha_{2} & \sin \alpha_{1}
\end{array}\right]}_{\mathbb{A}} \dot{r}""",
    "(120)": r"""D=\sin \alpha_{1}-\sin \alpha_{2}+\sin \left(\alpha_{1}-\alpha_{2}\right) .""",
    "(121)": r"""\phi: \alpha_{1}=40 \sin t, \alpha_{2}=-40 \sin (t+25)""",
    "(122)": r"""\dot{\alpha}_{1}=40 \cos t, \dot{\alpha}_{2}=-40 \cos (t+25)""",
    "(A1)": r"""& \boldsymbol{g}_{\delta}=\left[\begin{array}{lll}
1 & 0 & 0 \\
0 & 1 & 0 \\
0 & 0 & 1
\end{array}\right]+\frac{\partial\left[\begin{array}{lll}
\cos \theta & -\sin \theta & x \\
\sin \theta & \cos \theta & y \\
0 & 0 & 1
\end{array}\right]}{\partial x}\left|\delta_{x}+\frac{\partial\left[\begin{array}{lll}
\cos \theta & -\sin \theta & x \\
\sin \theta & \cos \theta & y \\
0 & 0 & 1
\end{array}\right]}{\partial y}\right| \delta_{y}""",
    "(A2)": r"""& \left.+\frac{\partial\left[\begin{array}{lll}
\cos \theta & -\sin \theta & x \\
\sin \theta & \cos \theta & y \\
0 & 0 & 1
\end{array}\right]}{\partial \theta} \right\rvert\, \delta_{\theta} \\
& \boldsymbol{g}_{\delta}=\left[\begin{array}{lll}
1 & 0 & 0 \\
0 & 1 & 0 \\
0 & 0 & 1
\end{array}\right]+\left[\begin{array}{lll}
0 & 0 & 1 \\
0 & 0 & 0 \\
0 & 0 & 0
\end{array}\right] \delta_{x}+\left[\begin{array}{lll}
0 & 0 & 0 \\
0 & 0 & 1 \\
0 & 0 & 0
\end{array}\right] \delta_{y}+\left[\begin{array}{ccc}
0 & -1 & 0 \\
1 & 0 & 0 \\
0 & 0 & 0
\end{array}\right] \delta_{\theta}""",
    "(A3)": r"""\xi=\frac{\left[\begin{array}{lll}
1 & 0 & 0 \\
0 & 1 & 0 \\
0 & 0 & 1
\end{array}\right]+\left[\begin{array}{lll}
0 & 0 & 1 \\
0 & 0 & 0 \\
0 & 0 & 0
\end{array}\right] \delta_{x}+\left[\begin{array}{lll}
0 & 0 & 0 \\
0 & 0 & 1 \\
0 & 0 & 0
\end{array}\right] \delta_{y}+\left[\begin{array}{ccc}
0 & -1 & 0 \\
1 & 0 & 0 \\
0 & 0 & 0
\end{array}\right] \delta_{\theta}-\left[\begin{array}{lll}
1 & 0 & 0 \\
0 & 1 & 0 \\
0 & 0 & 1
\end{array}\right]}{\delta t}""",
    "(A4)": r"""\xi=\lim _{\delta t \rightarrow 0}\left[\begin{array}{lll}
0 & 0 & 1 \\
0 & 0 & 0 \\
0 & 0 & 0
\end{array}\right] \delta_{x}+\lim _{\delta t \rightarrow 0}\left[\begin{array}{lll}
0 & 0 & 0 \\
0 & 0 & 1 \\
0 & 0 & 0
\end{array}\right] \delta_{y}+\lim _{\delta t \rightarrow 0}\left[\begin{array}{ccc}
0 & -1 & 0 \\
1 & 0 & 0 \\
0 & 0 & 0
\end{array}\right] \delta_{\theta}""",
    "(A5)": r"""\xi=\lim _{\delta t \rightarrow 0} \frac{\delta_{y}}{\delta t}\left[\begin{array}{lll}
0 & 0 & 1 \\
0 & 0 & 0 \\
0 & 0 & 0
\end{array}\right] \frac{\delta_{x}}{\delta t}+\left[\begin{array}{lll}
0 & 0 & 0 \\
0 & 0 & 1 \\
0 & 0 & 0
\end{array}\right] \lim _{\delta t \rightarrow 0} \frac{\delta_{y}}{\delta t}+\left[\begin{array}{ccc}
0 & -1 & 0 \\
1 & 0 & 0 \\
0 & 0 & 0
\end{array}\right] \lim _{\delta t \rightarrow 0} \frac{\delta_{\theta}}{\delta t}""",
    "(A6)": r"""\xi=\left[\begin{array}{lll}
0 & 0 & 1 \\
0 & 0 & 0 \\
0 & 0 & 0
\end{array}\right] \xi_{x}+\left[\begin{array}{lll}
0 & 0 & 0 \\
0 & 0 & 1 \\
0 & 0 & 0
\end{array}\right] \xi_{y}+\left[\begin{array}{ccc}
0 & -1 & 0 \\
1 & 0 & 0 \\
0 & 0 & 0
\end{array}\right] \xi_{\theta}=\left[\begin{array}{ccc}
0 & -\xi_{\theta} & \xi_{x} \\
\xi_{\theta} & 0 & \xi_{y} \\
0 & 0 & 0
\end{array}\right]""",
    "(A7)": r"""& g(t)=\exp \theta(t \hat{\tilde{\zeta}})=\exp \left(\left[\begin{array}{lll}
0 & -\xi_{\theta} & \xi_{x} \\
\xi_{\theta} & 0 & \xi_{y} \\
0 & 0 & 0
\end{array}\right] t\right)=\exp \left[\begin{array}{lll}
0 & -\xi_{\theta} & \xi_{x} \\
\xi_{\theta} & 0 & \xi_{y} \\
0 & 0 & 0
\end{array}\right] t \\
& =\left[\begin{array}{lll}
1 & 0 & 0 \\
0 & 1 & 0 \\
0 & 0 & 1
\end{array}\right]+\frac{1}{1!}\left[\begin{array}{ll}
{\left[\begin{array}{ll}
0 & -\xi_{\theta} \\
\xi_{\theta} & 0
\end{array}\right]} & {\left[\begin{array}{l}
\xi_{x} \\
\xi_{y}
\end{array}\right]} \\
0
\end{array}\right] t \\
& \left.+\frac{1}{2!}\left[\begin{array}{ll}
{\left[\begin{array}{ll}
-\left(\xi_{\theta}\right)^{2} & 0 \\
0 & -\left(\xi_{\theta}\right)^{2}
\end{array}\right]} \\
0 & 0
\end{array} \begin{array}{ll}
-\xi_{\theta} & \xi_{x} \\
\xi_{\theta} & \xi_{y}
\end{array}\right]\right] t \\
& \left.\left.+\frac{1}{3!}\left[\begin{array}{ll}
{\left[\begin{array}{ll}
0 & \left(\xi_{\theta}\right)^{3} \\
-\left(\xi_{\theta}\right)^{3} & 0
\end{array}\right]} \\
0 & 0
\end{array}\right] \begin{array}{l}
-\left(\xi_{\theta}\right)^{2} \\
-\left(\xi_{\theta}\right)^{2} \\
-\xi_{y}
\end{array}\right]\right] t""",
    "(A8)": r"""& \left.\left.+\frac{1}{4!}\left[\begin{array}{ll}
{\left[\begin{array}{ll}
\left(\xi_{\theta}\right)^{4} & 0 \\
0 & \left(\xi_{\theta}\right)^{4}
\end{array}\right]} \\
0 & 0
\end{array}\right] \begin{array}{l}
\left(\xi_{\theta}\right)^{3} \\
-\left(\xi_{\theta}\right)^{3} \\
-\xi_{y}
\end{array}\right]\right] t \\
& +\frac{1}{5!}\left[\begin{array}{ll}
{\left[\begin{array}{ll}
0 & -\left(\xi_{\theta}\right)^{5} \\
\left(\xi_{\theta}\right)^{5} & 0
\end{array}\right]} & {\left[\begin{array}{ll}
\left(\xi_{\theta}\right)^{4} & \xi_{x} \\
0 & {\left[\begin{array}{ll}
\left(\xi_{\theta}\right)^{4} & \xi_{y}
\end{array}\right]}
\end{array}\right] t}
\end{array}\right. \\
& \left.\left.+\frac{1}{6!}\left[\begin{array}{ll}
{\left[\begin{array}{ll}
-\left(\xi_{\theta}\right)^{6} & 0 \\
0 & -\left(\xi_{\theta}\right)^{6}
\end{array}\right]} \\
0 & 0
\end{array}\right] \begin{array}{ll}
0 & -\left(\xi_{\theta}\right)^{5} \\
-\left(\xi_{\theta}\right)^{5} & 0
\end{array}\right]\left[\begin{array}{l}
\xi_{x} \\
\xi_{y}
\end{array}\right]\right] t+\ldots, \\
& g(t)=\left[\begin{array}{cc}
{\left[\begin{array}{cc}
\cos \xi_{\theta} t & \sin \xi_{\theta} t \\
\sin \xi_{\theta} t & \cos \xi_{\theta} t
\end{array}\right] \quad\left[\begin{array}{c}
\left(\cos \xi_{\theta} t-1\right) \frac{\xi_{y}}{\xi_{\theta}}+\frac{\xi_{x}}{\xi_{\theta}} \sin \xi_{\theta} t \\
\left(\sin \xi_{\theta} t\right) \frac{\xi_{y}}{\xi_{\theta}}+\frac{\frac{\xi_{x}}{\xi}}{\xi_{\theta}}\left(1-\cos \xi_{\theta} t\right)
\end{array}\right]} \\
0 & 0
\end{array}\right]""",
    "(A9)": r"""\xi^{b}=g^{-1} \tilde{\xi}^{s} g=\left[\begin{array}{ccc}
\cos \theta & \sin \theta & -x \cos \theta-y \sin \theta \\
-\sin \theta & \cos \theta & x \sin \theta-\cos \theta \\
0 & 0 & 1
\end{array}\right]\left[\begin{array}{ccc}
0 & -\xi_{3}^{s} & \xi_{1}^{s} \\
z_{3}^{s} & 0 & \xi_{2}^{s} \\
0 & 0 & 0
\end{array}\right]\left[\begin{array}{ccc}
\cos \theta & -\sin \theta & \mathrm{x} \\
-\sin \theta & \cos \theta & \mathrm{y} \\
0 & 0 & 1
\end{array}\right]""",
    "(A10)": r"""\xi^{b}=g^{-1} \xi^{s} g=\left[\begin{array}{ccc}
\cos \theta & \sin \theta & -x \cos \theta-y \sin \theta \\
-\sin \theta & \cos \theta & x \sin \theta \theta-\cos \theta \\
0 & 0 & 1
\end{array}\right]\left[\begin{array}{ccc}
-\xi_{3}^{s} \sin \theta & -\xi_{3}^{s} \cos \theta & -\xi_{3}^{s} y+\xi_{1}^{s} \\
z_{3}^{s} \cos \theta & -\xi_{3}^{s} \sin \theta & \xi_{3}^{s} x+\xi^{s} \\
0 & 0 & 0
\end{array}\right]""",
    "(A11)": r"""\tilde{\xi}^{b}=g^{-1} \xi^{s} g=\left[\begin{array}{ccc}
A_{11} & A_{12} & A_{13} \\
A_{21} & A_{22} & A_{23} \\
0 & 0 & 0
\end{array}\right], \text { where }""",
    "(A12)": r"""& A_{11}=-\tilde{\xi}_{3}^{s} \cos \theta \sin \theta+\xi_{3}^{s} \sin \theta \cos \theta \text {, } \\
& A_{12}=-\xi_{3}^{s} \cos ^{2} \theta-\xi_{3}^{s} \sin ^{2} \theta, \\
& A_{13}=\xi_{1}^{s} \cos \theta+\xi_{2}^{s} \sin \theta+\xi_{3}^{s}(-y \cos \theta+x \sin \theta) \text {, } \\
& A_{21}=\xi_{3}^{s} \sin ^{2} \theta+\xi_{3}^{s} \cos ^{2} \theta, \\
& A_{22}=\xi_{3}^{s} \sin \theta \cos \theta-\zeta_{3}^{s} \cos \theta \sin \theta \text {, } \\
& A_{23}=-\xi_{1}^{s} \sin \theta+\xi_{2}^{s} \cos \theta+\xi_{3}^{s}(y \sin \theta+x \cos \theta) \text {, } \\
& \xi^{b}=\left[\begin{array}{ccc}
0 & -\xi_{3}^{s} & \xi_{1}^{s} \cos \theta+\xi_{2}^{s} \sin \theta+\xi_{3}^{s}(x \sin \theta-y \cos \theta) \\
\xi_{3}^{s} & 0 & -\xi_{1}^{s} \sin \theta+\xi_{2}^{s} \cos \theta+\xi_{3}^{s}(x \cos \theta+y \sin \theta) \\
0 & 0 & 0
\end{array}\right]""",
    "(A13)": r"""& \xi^{s}=g \xi^{b} g^{-1}==\left[\begin{array}{ccc}
\cos \theta & -\sin \theta & \mathrm{x} \\
-\sin \theta & \cos \theta & \mathrm{y} \\
0 & 0 & 1
\end{array}\right]\left[\begin{array}{ccc}
0 & -\tilde{\xi}_{3}^{b} & \tilde{\xi}_{1}^{b} \\
\tilde{\xi}_{3}^{b} & 0 & \tilde{\xi}_{2}^{b} \\
0 & 0 & 0
\end{array}\right]\left[\begin{array}{ccc}
\cos \theta & \sin \theta & -x \cos \theta-y \sin \theta \\
-\sin \theta & \cos \theta & x \sin \theta \theta-\cos \theta \\
0 & 0 & 1
\end{array}\right]""",
    "(A14)": r"""& \xi^{s}=g \xi^{b} g^{-1}==\left[\begin{array}{ccc}
\cos \theta & -\sin \theta & \mathrm{x} \\
-\sin \theta & \cos \theta & \mathrm{y} \\
0 & 0 & 1
\end{array}\right]\left[\begin{array}{ccc}
-\xi_{3}^{b} \sin \theta & -\xi_{3}^{b} \cos \theta & -\xi_{3}^{b}(x \sin \theta-y \cos \theta)+\xi_{1}^{b} \\
\xi_{3}^{b} \cos \theta & -\xi_{3}^{b} \sin \theta & \xi_{3}^{b}(-x \cos \theta-y \sin \theta)+\xi_{2}^{b} \\
0 & 0 & 0
\end{array}\right] \text {, }""",
    "(A15)": r"""& \xi^{\mathcal{S}}=g \xi^{b} g^{-1}=\left[\begin{array}{ccc}
B_{11} & B_{12} & B_{13} \\
B_{21} & B_{22} & B_{23} \\
0 & 0 & 0
\end{array}\right]""",
    "(A16)": r"""B_{11}=\xi_{3}^{b} \cos \theta \sin \theta-\xi_{3}^{b} \sin \theta \cos \theta \\
B_{12}=-\xi_{3}^{b} \cos ^{2} \theta-\xi_{3}^{b} \sin ^{2} \theta, \\
B_{13}=-\xi_{3}^{b}\left(x \sin \theta \cos \theta-y \cos ^{2} \theta\right)+\xi_{1}^{b} \cos \theta+\xi_{3}^{b}\left(x \cos \theta \sin \theta+\mathrm{y} \theta \sin ^{2} \theta\right)-\xi_{2}^{b} \sin \theta, \\
B_{21}=\xi_{3}^{b} \sin ^{2} \theta+\xi_{3}^{b} \cos ^{2} \theta, \\
B_{22}=-\xi_{3}^{b} \sin \theta \cos \theta+\xi_{3}^{b} \cos \theta \sin \theta, \\
B_{23}=-\xi_{3}^{b}\left(x \sin ^{2} \theta-y \sin \theta \cos \theta\right)+\xi_{1}^{b} \sin \theta+\xi_{3}^{b}\left(-x \cos ^{2} \theta+\mathrm{y} \theta \cos \theta \sin \theta\right)-\xi_{2}^{b} \cos \theta, \\
\xi^{s}=\left[\begin{array}{ccc}
0 & -\xi_{3}^{b} & \xi_{1}^{b} \cos \theta-\xi_{2}^{b} \cos \theta+y \xi_{3}^{b} \\
\xi_{3}^{b} & 0 & \xi_{1}^{b} \sin \theta+\xi_{2}^{b} \cos \theta-x \xi_{3}^{b} \\
0 & 0 & 0
\end{array}\right]""",
    "(A17)": r"""f_{1 g_{2}}=h_{2 g_{2}} \cdot f_{1 h_{2}}""",
    "(A18)": r"""f_{1 h_{2}}=\left[\begin{array}{ccc}
\cos \alpha_{1} & -\sin \alpha_{1} & 0 \\
\sin \alpha_{1} & \cos \alpha_{1} & 0 \\
0 & 0 & 1
\end{array}\right]""",
    "(A19)": r"""f_{1 g_{2}}=\left[\begin{array}{ccc}
\cos \theta & -\sin \theta & x+\frac{L}{2} \cos \theta \\
\sin \theta & \cos \theta & y+\frac{L}{2} \sin \theta \\
0 & 0 & 1
\end{array}\right]\left[\begin{array}{ccc}
\cos \alpha_{1} & -\sin \alpha_{1} & 0 \\
\sin \alpha_{1} & \cos \alpha_{1} & 0 \\
0 & 0 & 1
\end{array}\right]""",
    "(A20)": r"""& f_{1 g_{2}}=\left[\begin{array}{ccc}
\cos \left(\theta+\alpha_{1}\right) & -\sin \left(\theta+\alpha_{1}\right) & x+\frac{L}{2} \cos \theta \\
\sin \left(\theta+\alpha_{1}\right) & \cos \left(\theta+\alpha_{1}\right) & y+\frac{L}{2} \sin \theta \\
0 & 0 & 1
\end{array}\right], \\
& f_{1 g_{2}}=\left[\begin{array}{ccc}
\cos \left(\theta+\alpha_{1}\right) & -\sin \left(\theta+\alpha_{1}\right) & x+\frac{L}{2} \cos \theta \\
\sin \left(\theta+\alpha_{1}\right) & \cos \left(\theta+\alpha_{1}\right) & y+\frac{L}{2} \sin \theta \\
0 & 0 & 1
\end{array}\right]""",
    "(A21)": r"""g_{1 g_{2}}=f_{1 g_{2}} \cdot g_{1 f_{1}}=f_{1 g_{2}}\left[\begin{array}{lll}
1 & 0 & \frac{L}{2} \\
0 & 1 & 0 \\
0 & 0 & 1
\end{array}\right]""",
    "(A22)": r"""g_{1 g_{2}}=\left[\begin{array}{ccc}
\cos \left(\theta+\alpha_{1}\right) & -\sin \left(\theta+\alpha_{1}\right) & x+\frac{L}{2} \cos \left(\theta+\alpha_{1}\right)+\frac{L}{2} \cos \theta \\
\sin \left(\theta+\alpha_{1}\right) & \cos \left(\theta+\alpha_{1}\right) & y+\frac{L}{2} \sin \left(\theta+\alpha_{1}\right)+\frac{L}{2} \sin \theta \\
0 & 0 & 1
\end{array}\right]""",
    "(A23)": r"""h_{1 g_{2}}=g_{1 g_{2}} \cdot h_{1 g_{1}}=g_{1 g_{2}} \cdot\left[\begin{array}{lll}
1 & 0 & \frac{L}{2} \\
0 & 1 & 0 \\
0 & 0 & 1
\end{array}\right]""",
    "(A24)": r"""h_{1 g_{2}}=\left[\begin{array}{ccc}
\cos \left(\theta+\alpha_{1}\right) & -\sin \left(\theta+\alpha_{1}\right) & x+L \cos \left(\theta+\alpha_{1}\right)+\frac{L}{2} \cos \theta \\
\sin \left(\theta+\alpha_{1}\right) & \cos \left(\theta+\alpha_{1}\right) & y+L \sin \left(\theta+\alpha_{1}\right)+\frac{L}{2} \sin \theta \\
0 & 0 & 1
\end{array}\right]""",
    "(A25)": r"""& h_{3 g_{2}}=f_{2 g_{2}} \cdot h_{3 f_{2}}=f_{2 g_{2}}\left[\begin{array}{ccc}
\cos \alpha_{2} & \sin \alpha_{2} & 0 \\
-\sin \alpha_{2} & \cos \alpha_{2} & 0 \\
0 & 0 & 1
\end{array}\right] \text {, }""",
    "(A26)": r"""& h_{3 g_{2}}=\left[\begin{array}{ccc}
\cos \left(\alpha_{2}-\theta\right) & \sin \left(\alpha_{2}-\theta\right) & x-\frac{L}{2} \cos \theta \\
-\sin \left(\alpha_{2}-\theta\right) & \cos \left(\alpha_{2}-\theta\right) & y-\frac{L}{2} \sin \theta \\
0 & 0 & 1
\end{array}\right]""",
    "(A27)": r"""& g_{3 g_{2}}=h_{3 g_{2}} \cdot g_{3 h_{3}}=h_{3 g_{2}}\left[\begin{array}{ccc}
1 & 0 & -\frac{L}{2} \\
0 & 1 & 0 \\
0 & 0 & 1
\end{array}\right]""",
    "(A28)": r"""& g_{3 g_{2}}=\left[\begin{array}{ccc}
\cos \left(\alpha_{2}-\theta\right) & \sin \left(\alpha_{2}-\theta\right) & x-\frac{L}{2} \cos \left(\alpha_{2}-\theta\right)-\frac{L}{2} \cos \theta \\
-\sin \left(\alpha_{2}-\theta\right) & \cos \left(\alpha_{2}-\theta\right) & y+\frac{L}{2} \sin \left(\alpha_{2}-\theta\right)-\frac{L}{2} \sin \theta \\
0 & 0 & 1
\end{array}\right]""",
    "(A29)": r"""& f_{3 g_{2}}=g_{3 g_{2}} \cdot f_{3 g_{3}}=g_{3 g_{2}}\left[\begin{array}{ccc}
1 & 0 & -\frac{L}{2} \\
0 & 1 & 0 \\
0 & 0 & 1
\end{array}\right]""",
    "(A30)": r"""& f_{3 g_{2}}=\left[\begin{array}{ccc}
\cos \left(\alpha_{2}-\theta\right) & \sin \left(\alpha_{2}-\theta\right) & x-L \cos \left(\alpha_{2}-\theta\right)-\frac{L}{2} \cos \theta \\
-\sin \left(\alpha_{2}-\theta\right) & \cos \left(\alpha_{2}-\theta\right) & y+L \sin \left(\alpha_{2}-\theta\right)-\frac{L}{2} \sin \theta \\
0 & 0 & 1
\end{array}\right]""",
    "(A31)": r"""\xi_{f_{1}}=A d_{f 1, f^{\prime}{ }_{1}}^{-1} \xi_{f^{\prime}{ }_{1}}=\left[\begin{array}{ccc}
\cos \alpha_{1} & \sin \alpha_{1} & 0 \\
-\sin \alpha_{1} & \cos \alpha_{1} & 0 \\
0 & 0 & 1
\end{array}\right] \overbrace{(\underbrace{\left[\begin{array}{c}
\xi^{y}+\xi^{x} \\
\xi^{\theta}
\end{array}\right]}_{\xi_{h_{2}}}]}^{\xi^{\theta} \frac{L}{2}}+\left[\begin{array}{c}
0 \\
0 \\
\dot{\alpha}_{1}
\end{array}\right])""",
    "(A32)": r"""\xi_{f^{\prime}}=""",
    "(A33)": r"""\xi_{g_{1}}=A d_{g 1, f_{1}}^{-1} \xi_{f_{1}}=\left[\begin{array}{lll}
1 & 0 & 0 \\
0 & 1 & \frac{L}{2} \\
0 & 0 & 1
\end{array}\right]\left[\begin{array}{c}
\xi^{x} \cos \alpha_{1}+\left(\xi^{y}+\xi^{\theta} \frac{L}{2}\right) \sin \alpha_{1} \\
-\xi^{x} \sin \alpha_{1}+\left(\xi^{y}+\xi^{\theta} \frac{L}{2}\right) \cos \alpha_{1} \\
\xi^{\theta}+\dot{\alpha}_{1}
\end{array}\right]""",
    "(A34)": r"""\xi_{g_{1}}=\left[\begin{array}{c}
\xi^{x} \cos \alpha_{1}+\left(\xi^{y}+\xi^{\theta} \frac{L}{2}\right) \sin \alpha_{1} \\
-\xi^{x} \sin \alpha_{1}+\frac{L}{2}\left(\xi^{\theta}+\dot{\alpha}_{1}\right)+\left(\xi^{y}+\xi^{\theta} \frac{L}{2}\right) \cos \alpha_{1} \\
\xi^{\theta}+\dot{\alpha}_{1}
\end{array}\right]""",
    "(A35)": r"""=\left[\begin{array}{ccc}
\xi_{h_{1}}=A d_{h 1, g_{1}}^{-1} \xi_{g_{1}} \xi_{h_{1}}= \\
0 & 1 & \frac{L}{2} \\
0 & 0 & 1
\end{array}\right]\left[\begin{array}{c}
\xi^{x} \cos \alpha_{1}+\left(\xi^{y}+\xi^{\theta} \frac{L}{2}\right) \sin \alpha_{1} \\
-\xi^{x} \sin \alpha_{1}+\frac{L}{2}\left(\xi^{\theta}+\dot{\alpha}_{1}\right)+\left(\xi^{y}+\xi^{\theta} \frac{L}{2}\right) \cos \alpha_{1} \\
\xi^{\theta}+\dot{\alpha}_{1}
\end{array}\right], \\
\xi h_{1}=\left[\begin{array}{c}
\xi^{x} \cos \alpha_{1}+\left(\xi^{y}+\xi^{\theta} \frac{L}{2}\right) \sin \alpha_{1} \\
-\xi^{x} \sin \alpha_{1}+\mathrm{L}\left(\xi^{\theta}+\dot{\alpha}_{1}\right)+\left(\xi^{y}+\xi^{\theta} \frac{L}{2}\right) \cos \alpha_{1} \\
\xi^{\theta}+\dot{\alpha}_{1}
\end{array}\right]""",
    "(A37)": r"""\xi_{h_{3}}=A d_{h 3, h_{3}^{\prime}}^{-1} \xi_{h^{\prime}{ }_{3}}=\left[\begin{array}{ccc}
\cos \alpha_{2} & -\sin \alpha_{2} & 0 \\
\sin \alpha_{2} & \cos \alpha_{2} & 0 \\
0 & 0 & 1
\end{array}\right] \overbrace{(\underbrace{\left.\left[\begin{array}{c}
0 \\
0 \\
-\dot{\alpha}_{2}
\end{array}\right]\right)}_{\left(\begin{array}{c}
\xi_{f_{2}} \\
\xi^{y}-\xi^{\theta} \frac{L}{2} \\
\xi^{\theta}
\end{array}\right]}}^{\xi_{h^{\prime}}{ }_{3}}""",
    "(A38)": r"""\xi_{h_{3}}=\left[\begin{array}{c}
\xi^{x} \cos \alpha_{2}-\left(\xi^{y}-\xi^{\theta} \frac{L}{2}\right) \sin \alpha_{2} \\
\xi^{x} \sin \alpha_{2}+\left(\xi^{y}-\xi^{\theta} \frac{L}{2}\right) \cos \alpha_{2} \\
\xi^{\theta}-\dot{\alpha}_{2}
\end{array}\right]""",
    "(A39)": r"""\xi_{g_{3}}=A d_{g 3, h_{3}}^{-1} \xi_{h_{3}}=\left[\begin{array}{ccc}
1 & 0 & 0 \\
0 & 1 & -\frac{L}{2} \\
0 & 0 & 1
\end{array}\right]\left[\begin{array}{c}
\xi^{x} \cos \alpha_{2}-\left(\xi^{y}-\xi^{\theta} \frac{L}{2}\right) \sin \alpha_{2} \\
\xi^{x} \sin \alpha_{2}+\left(\xi^{y}-\xi^{\theta} \frac{L}{2}\right) \cos \alpha_{2} \\
\xi^{\theta}-\dot{\alpha}_{2}
\end{array}\right]""",
    "(A40)": r"""\xi_{g_{3}}=\left[\begin{array}{c}
\xi^{x} \cos \alpha_{2}-\left(\xi^{y}-\xi^{\theta} \frac{L}{2}\right) \sin \alpha_{2} \\
\xi^{x} \sin \alpha_{2}-\frac{L}{2}\left(\xi^{\theta}-\dot{\alpha}_{2}\right)+\left(\xi^{y}-\xi^{\theta} \frac{L}{2}\right) \cos \alpha_{2} \\
\xi^{\theta}-\dot{\alpha}_{2}
\end{array}\right]""",
    # the unnumbered inline display after (70), registered as (70′)
    "(70′)": r"""=\left[\begin{array}{ccc}-\dot{\theta} \sin \theta \cos \beta-\dot{\theta} \cos \theta \sin \beta & \dot{\theta} \sin \theta \sin \beta-\dot{\theta} \cos \theta \cos \beta & -u \dot{\theta} \sin \theta-v \dot{\theta} \cos \theta+\dot{x} \\ \dot{\theta} \cos \theta \cos \beta-\dot{\theta} \sin \theta \sin \beta & -\dot{\theta} \cos \theta \sin \beta-\dot{\theta} \sin \theta \cos \beta & u \dot{\theta} \cos \theta-v \dot{\theta} \sin \theta+\dot{y} \\ 0 & 0 & 1\end{array}\right]""",
}
