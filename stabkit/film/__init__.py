"""Film layer: bore geometry, Reynolds solvers, closed forms and film coefficients.

The names below are imported from their modules on first use, so that a module that needs
only the value objects (the coefficients, the geometry) does not load the solvers.
"""

from ..lazy import lazy_names

_MODULE_OF = {"FilmCoefficients": "coefficients", "load_frame_rotation": "coefficients",
              "BearingGeometry": "geometry", "Groove": "geometry", "Lobe": "geometry",
              "Equilibrium": "incompressible", "FilmSolution": "incompressible",
              "ReynoldsProblem": "incompressible", "equilibrium": "incompressible"}

__all__ = list(_MODULE_OF)


__getattr__, __dir__ = lazy_names(__name__, _MODULE_OF, globals())
