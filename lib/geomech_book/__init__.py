"""geomech_book: the book's own code, beside the reusable library :mod:`geomech`.

* :mod:`geomech_book.paper` and :mod:`geomech_book.errata`: the article as data (its printed
  equations and claims, by section) and their comparison with the derivations;
* :mod:`geomech_book.figures`: the paper's figures, reproduced from the model, one module
  per chapter;
* :mod:`geomech_book.explorers`: the chapters' interactive explorers (ipywidgets);
* :mod:`geomech_book.drawing`: drawing snakes, connection fields, the singular set and
  gaits on your own matplotlib axes (the one drawing path the figures and explorers use);
* :mod:`geomech_book.manifolds`: charts, atlases, transition maps, the torus and sphere
  embeddings and tangent vectors (the manifolds chapter's mathematics, numerically);
* :mod:`geomech_book.plotting`, :mod:`geomech_book.plotting3d`: the plotting style;
* :mod:`geomech_book.demos`: demonstrations that only a chapter needs.

Chapters import both packages: the mathematics from ``geomech``, the pictures, explorers and
the paper from here.
"""
