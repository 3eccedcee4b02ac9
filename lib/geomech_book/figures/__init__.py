"""The paper's figures, reproduced by the library from the model: one module per chapter.

Import a chapter's figures from its module, e.g. ``from geomech_book.figures.snake_frames import
figure6``; every module is also reachable as an attribute, ``geomech_book.figures.snake_frames``.
``figure4`` (chapter "SE(2) and its actions") is re-exported here.
"""

from geomech_book.figures.actions import figure4

__all__ = ["figure4"]

