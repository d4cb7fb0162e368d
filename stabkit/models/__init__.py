"""python-control models: the blocks of rotor, film, bush and support and their wiring.

* :mod:`stabkit.models.blocks`: the rotor mass, film (constant coefficients or a fitted
  gas-film impedance, whose states join the model), bush and support blocks, and the helpers
  that join them by signal name;
* :mod:`stabkit.models.point_mass`: the rotor mass on one bearing, rigidly mounted or on a
  bush and a flexible support (seed paper eqs. 2, 4 and 14), :class:`RotorBearingSystem`
  and the dimensionless groups;
* :mod:`stabkit.models.rigid_rotor`: the rigid rotor on two bearings;
* :mod:`stabkit.models.fe_rotor`: the finite-element rotor, full or reduced by
  Craig-Bampton, on its bearings;
* :mod:`stabkit.models.affine`: the state matrix of the point mass on its support, affine
  in the support stiffness and damping, for maps, root loci and the support optimiser.
"""

from .affine import AffineSupportModel
from .blocks import (bush_block, film_block, impedance_film_block, rotor_block,
                     support_block)
from .fe_rotor import fe_rotor_bearing_model, fe_rotor_model
from .point_mass import (DimensionlessGroups, RotorBearingSystem, flexible_support_model,
                         rigid_support_model)
from .rigid_rotor import rigid_rotor_block, two_bearing_model

__all__ = [
    "AffineSupportModel",
    "rotor_block", "film_block", "impedance_film_block", "bush_block", "support_block",
    "rigid_support_model", "flexible_support_model",
    "RotorBearingSystem", "DimensionlessGroups",
    "rigid_rotor_block", "two_bearing_model", "fe_rotor_model", "fe_rotor_bearing_model",
]
