r"""The symbols shared by the transcriptions of the paper (its notation, Sections 2-3).

Every record of :mod:`geomech_book.paper` that writes a pose, a rate or a twist uses these,
so that a printed form and a derivation compare symbol for symbol.
"""

from __future__ import annotations

import sympy as sp

from geomech import symbolic

#: Pose ``g = (x, y, theta)`` (paper eq. (11)).
x, y, theta = sp.symbols("x y theta", real=True)
#: Acting element ``h = (u, v, beta)`` (paper eq. (11)).
u, v, beta = sp.symbols("u v beta", real=True)
#: The translation written ``x_1, y_1`` in paper eq. (20).
x1, y1 = sp.symbols("x_1 y_1", real=True)
#: Time.
t = sp.Symbol("t", real=True)
#: Coordinate rates ``g_dot = (x_dot, y_dot, theta_dot)`` (paper eqs. (57)-(79)).
xdot, ydot, thetadot = sp.symbols("xdot ydot thetadot", real=True)
#: Twist components ``(xi_x, xi_y, xi_theta)`` (paper eqs. (45)-(47), (A6), (95)).
xi_x, xi_y, xi_theta = symbolic.twist_symbols()
#: Spatial velocity components ``xi_1^s, xi_2^s, xi_3^s`` (paper eqs. (91)-(93), App. C).
xi_s = sp.symbols("xi_1^s xi_2^s xi_3^s", real=True)
#: Body velocity components ``xi_1^b, xi_2^b, xi_3^b`` (paper eqs. (91)-(93), App. C).
xi_b = sp.symbols("xi_1^b xi_2^b xi_3^b", real=True)
#: A body point ``(p_x^b, p_y^b)`` (paper eqs. (18)-(19)).
p_bx, p_by = sp.symbols("p_x^b p_y^b", real=True)
#: Infinitesimal coordinate changes ``delta_x, delta_y, delta_theta`` (paper eq. (A2)).
delta_x, delta_y, delta_theta = sp.symbols("delta_x delta_y delta_theta", real=True)
#: The components ``h = (h_1, h_2)``, ``g = (g_1, g_2)`` of paper eq. (26) (translations of R^2).
h1, h2, g1, g2 = sp.symbols("h_1 h_2 g_1 g_2", real=True)

#: The pose, the acting element and the rates as tuples.
POSE = (x, y, theta)
ACTOR = (u, v, beta)
RATES = (xdot, ydot, thetadot)
#: ``cos theta, sin theta`` and ``cos beta, sin beta``, as the printed matrices write them.
cos_theta, sin_theta = sp.cos(theta), sp.sin(theta)
cos_beta, sin_beta = sp.cos(beta), sp.sin(beta)

