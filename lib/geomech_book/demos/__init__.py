"""Demonstrations that only a chapter of the book needs (series, sampled velocities, the snake's
axle geometry, convergence studies...), built on ``geomech``."""
