"""Planar locomotion: the kinematic snake and its motion (paper Section 3 and Appendix D).

* :mod:`geomech.locomotion.snake`: the model, ``KinematicSnake`` (link frames, Jacobians,
  Pfaffian constraints, the local connection ``xi = A(alpha) alpha_dot``);
* :mod:`geomech.locomotion.reconstruction`: the motion along a gait, ``simulate`` and the
  ``Trajectory`` it returns, with the singular crossings resolved, and ``check_gait``, which
  reports them (and the gait's consistency) before a simulation;
* :mod:`geomech.locomotion.gaits`: closed loops in shape space (``FourierGait``,
  ``EllipseGait``, ``FunctionGait``, the paper's ``paper_gait``, Hirose's ``serpenoid_gait``);
* :mod:`geomech.locomotion.connection_fields`: connection vector fields, height functions
  and Stokes estimates of the net motion per cycle;
* :mod:`geomech.locomotion.body_frames`: the connection in another body frame
  ``g_b beta(alpha)`` (the links' centroid with their mean heading, or Hatton and Choset's
  minimum perturbation coordinates);
* :mod:`geomech.locomotion.gait_design`: the Fourier gait that moves the snake farthest (or
  most efficiently) per cycle within joint limits and a margin from the singular set (scipy);
* :mod:`geomech.locomotion.hatton`: converters to the rear-to-front, ``xi = -A alpha_dot``
  convention of Hatton and Choset.
"""

from __future__ import annotations

from geomech.locomotion.gaits import EllipseGait, FourierGait, FunctionGait, Gait, paper_gait, serpenoid_gait
from geomech.locomotion.hatton import (
    connection_from_hatton, connection_to_hatton, link_index_to_hatton, shape_from_hatton, shape_to_hatton,
)
from geomech.locomotion.snake import KinematicSnake
from geomech.locomotion.reconstruction import GaitCheck, Trajectory, check_gait, simulate
from geomech.locomotion.body_frames import (PolynomialFrame, centroid_frame, connection_in_frame, frame_velocity,
                                            minimum_perturbation_frame)
from geomech.locomotion.gait_design import (OBJECTIVES, GaitDesign, default_start, design_gait, first_order_objective,
                                            path_length)
from geomech.locomotion import body_frames, gait_design, connection_fields, gaits, hatton, reconstruction, snake

__all__ = [
    "KinematicSnake", "Trajectory", "simulate", "check_gait", "GaitCheck",
    *gaits.__all__,  # Gait, FourierGait, EllipseGait, FunctionGait, paper_gait, serpenoid_gait
    *hatton.__all__,  # shape_to_hatton, shape_from_hatton, connection_to_hatton, ..., link_index_to_hatton
    "centroid_frame", "connection_in_frame", "frame_velocity", "PolynomialFrame", "minimum_perturbation_frame",
    "design_gait", "default_start", "GaitDesign", "first_order_objective", "path_length", "OBJECTIVES",
]
