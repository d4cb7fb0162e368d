"""Lubricants: oils (viscosity and density at the film temperature) and gases (viscosity).

An oil is given by its dynamic viscosity and density, by its kinematic viscosity and
density, or by two kinematic viscosities (any two temperatures, usually 40 and 100 C) from
which the ASTM D341 (Walther) relation

    log10(log10(nu + 0.7)) = A - B log10(T),     nu in cSt, T in K,

gives the viscosity at other temperatures. An ISO VG grade fixes the kinematic viscosity at
40 C (ISO 3448: the grade number in cSt); its viscosity at another temperature needs the
viscosity at a second temperature (from the oil's data sheet).

References
----------
.. [1] ASTM D341, Standard practice for viscosity-temperature equations and charts for
   liquid petroleum or hydrocarbon products.
.. [2] ISO 3448:1992, Industrial liquid lubricants - ISO viscosity classification.

Gases (:class:`Gas`) are given by Sutherland's law for the dynamic viscosity,

    mu(T) = mu_ref (T / T_ref)^(3/2) (T_ref + S) / (T + S),

with the constants of air from the U.S. Standard Atmosphere [3] and of helium fitted to the
NIST reference correlation [4] (see :meth:`Gas.air`, :meth:`Gas.helium`), or by a constant
viscosity (:meth:`Gas.from_viscosity`). The isothermal gas film needs nothing else: its
density follows the pressure, and the bearing number uses the viscosity alone.

.. [3] U.S. Standard Atmosphere, 1976, NOAA / NASA / USAF, Washington (1976), eq. (51):
   mu = beta T^(3/2) / (T + S), beta = 1.458e-6 kg/(m s K^(1/2)), S = 110.4 K.
.. [4] V. D. Arp, R. D. McCarty, D. G. Friend, "Thermophysical properties of helium-4 from
   0.8 to 1500 K with pressures to 2000 MPa", NIST Technical Note 1334 (revised), 1998.
.. [5] W. Sutherland, "The viscosity of gases and molecular force", Phil. Mag. (5) 36
   (1893) 507-531.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from .errors import InputError
from .errors import positive as _positive

__all__ = ["ISO_VG_GRADES", "SILICONE_GRADES", "Gas", "Oil", "walther_viscosity"]

#: ISO 3448 grades: mid-point kinematic viscosity at 40 C [cSt].
ISO_VG_GRADES = (2, 3, 5, 7, 10, 15, 22, 32, 46, 68, 100, 150, 220, 320, 460, 680, 1000,
                 1500, 2200, 3200)

#: Polydimethylsiloxane (silicone) damping fluids: nominal kinematic viscosity at 25 C [cSt]
#: -> density at 25 C [kg/m^3] (XIAMETER PMX-200 Silicone Fluid product information,
#: specific gravity at 25 C).
SILICONE_GRADES = {0.65: 761.0, 1: 818.0, 1.5: 853.0, 2: 873.0, 3: 898.0, 5: 918.0,
                   10: 935.0, 20: 950.0, 50: 960.0, 100: 965.0, 200: 968.0, 350: 970.0,
                   500: 971.0, 1000: 971.0}

_CST = 1e-6     # m^2/s per cSt
_KELVIN = 273.15


def walther_viscosity(nu1: float, T1: float, nu2: float, T2: float, T: float) -> float:
    """Kinematic viscosity at T from two points by ASTM D341 (Walther) [m^2/s].

    Parameters
    ----------
    nu1, nu2 : float
        Kinematic viscosities [m^2/s] at temperatures T1, T2 [K] (T1 != T2).
    T : float
        Temperature [K].
    """
    if T1 == T2:
        raise InputError("the two viscosity temperatures must differ.")
    z = [np.log10(np.log10(n / _CST + 0.7)) for n in (nu1, nu2)]
    B = (z[0] - z[1]) / (np.log10(T2) - np.log10(T1))
    A = z[0] + B * np.log10(T1)
    return float((10 ** (10 ** (A - B * np.log10(T))) - 0.7) * _CST)


@dataclass(frozen=True)
class Oil:
    """An incompressible lubricant at its film temperature.

    Parameters
    ----------
    viscosity : float
        Dynamic viscosity mu [Pa s].
    density : float
        Density rho [kg/m^3].
    name : str
        Label for reports.

    Examples
    --------
    >>> oil = Oil.iso_vg(32, density=863.0)
    >>> oil.name
    'ISO VG 32'
    >>> round(Oil.from_kinematic(22e-6, 950.0).viscosity, 6)
    0.0209
    """

    viscosity: float
    density: float = 870.0
    name: str = "oil"

    def __post_init__(self) -> None:
        _positive("oil viscosity", self.viscosity, "Pa s")
        _positive("oil density", self.density, "kg/m^3")

    @property
    def kinematic_viscosity(self) -> float:
        """nu = mu / rho [m^2/s]."""
        return self.viscosity / self.density

    @classmethod
    def from_kinematic(cls, kinematic_viscosity: float, density: float,
                       name: str = "oil") -> "Oil":
        """Oil from its kinematic viscosity [m^2/s] and density [kg/m^3]."""
        nu = _positive("kinematic viscosity", kinematic_viscosity, "m^2/s")
        return cls(nu * _positive("oil density", density, "kg/m^3"), density, name)

    @classmethod
    def silicone(cls, grade: float) -> "Oil":
        """Silicone (PDMS) damping fluid of a nominal grade, at 25 C.

        Parameters
        ----------
        grade : float
            Nominal kinematic viscosity [cSt], one of :data:`SILICONE_GRADES`.

        Raises
        ------
        InputError
            For a grade that is not in the table.
        """
        if grade not in SILICONE_GRADES:
            raise InputError(f"silicone oil grade must be one of "
                             f"{', '.join(f'{g:g}' for g in SILICONE_GRADES)} cSt, got "
                             f"{grade!r}; give another oil with Oil.from_kinematic.")
        return cls.from_kinematic(grade * _CST, SILICONE_GRADES[grade],
                                  f"silicone {grade:g} cSt")

    @classmethod
    def from_two_points(cls, nu1: float, T1: float, nu2: float, T2: float,
                        temperature: float, density: float, name: str = "oil") -> "Oil":
        """Oil at ``temperature`` [K] from two kinematic viscosities (ASTM D341).

        Parameters
        ----------
        nu1, nu2 : float
            Kinematic viscosities [m^2/s] at temperatures T1, T2 [K].
        temperature : float
            Film temperature [K].
        density : float
            Density at the film temperature [kg/m^3].
        """
        for n, v in (("nu1", nu1), ("nu2", nu2)):
            _positive(n, v, "m^2/s")
        for n, v in (("T1", T1), ("T2", T2), ("temperature", temperature)):
            _positive(n, v, "K")
        nu = walther_viscosity(nu1, T1, nu2, T2, temperature)
        return cls.from_kinematic(nu, density, name)

    @classmethod
    def iso_vg(cls, grade: int, temperature: float = 40.0 + _KELVIN, density: float = 870.0,
               viscosity_100C: float | None = None) -> "Oil":
        """Mineral oil of an ISO VG grade (ISO 3448).

        Parameters
        ----------
        grade : int
            ISO VG grade, the kinematic viscosity at 40 C [cSt].
        temperature : float
            Film temperature [K].
        density : float
            Density at the film temperature [kg/m^3].
        viscosity_100C : float, optional
            Kinematic viscosity at 100 C [m^2/s], needed for any temperature but 40 C.
        """
        if grade not in ISO_VG_GRADES:
            raise InputError(f"ISO VG grade must be one of {', '.join(map(str, ISO_VG_GRADES))}, "
                             f"got {grade}.")
        nu40 = grade * _CST
        name = f"ISO VG {grade}"
        if abs(temperature - (40.0 + _KELVIN)) < 1e-9:
            return cls.from_kinematic(nu40, density, name)
        if viscosity_100C is None:
            raise InputError(f"{name} at {temperature - _KELVIN:.4g} C needs its viscosity at "
                             "100 C (from the oil's data sheet).")
        return cls.from_two_points(nu40, 40.0 + _KELVIN, viscosity_100C, 100.0 + _KELVIN,
                                   temperature, density, name)


# --------------------------------------------------------------------------- gases

_ROOM = 20.0 + _KELVIN


@dataclass(frozen=True)
class Gas:
    """A gas lubricant: dynamic viscosity by Sutherland's law (or constant).

    Parameters
    ----------
    name : str
        Label for reports.
    reference_viscosity : float
        mu_ref, the viscosity at ``reference_temperature`` [Pa s].
    reference_temperature : float
        T_ref [K].
    sutherland_constant : float or None
        S [K]; None for a viscosity independent of temperature.
    temperature : float
        Film temperature [K] at which :attr:`viscosity` is taken (default 20 C).

    Notes
    -----
    mu(T) = mu_ref (T / T_ref)^(3/2) (T_ref + S) / (T + S) (Sutherland [5]). The law fits
    air to better than about 1 % from 250 to 450 K; helium follows it less well (about
    0.6 % over the same range with the fitted constants, 2 % at 200 and 600 K).

    Examples
    --------
    Air at 20 degC, Sutherland's law:

    >>> round(Gas.air().viscosity * 1e6, 2)
    18.13
    """

    name: str
    reference_viscosity: float
    reference_temperature: float = 273.15
    sutherland_constant: float | None = None
    temperature: float = _ROOM

    def __post_init__(self) -> None:
        if not isinstance(self.name, str):
            raise InputError(f"gas name must be a string, got {self.name!r}.")
        for field, unit in (("reference_viscosity", "Pa s"), ("reference_temperature", "K"),
                            ("temperature", "K")):
            object.__setattr__(self, field,
                               _positive(f"gas {field.replace('_', ' ')}",
                                             getattr(self, field), unit))
        if self.sutherland_constant is not None:
            object.__setattr__(self, "sutherland_constant",
                               _positive("gas Sutherland constant",
                                             self.sutherland_constant, "K"))

    def viscosity_at(self, temperature: float) -> float:
        """Dynamic viscosity at ``temperature`` [K] by Sutherland's law [Pa s]."""
        T = _positive("gas temperature", temperature, "K")
        if self.sutherland_constant is None:
            return self.reference_viscosity
        S, T0 = self.sutherland_constant, self.reference_temperature
        return float(self.reference_viscosity * (T / T0) ** 1.5 * (T0 + S) / (T + S))

    @property
    def viscosity(self) -> float:
        """Dynamic viscosity at the film temperature :attr:`temperature` [Pa s]."""
        return self.viscosity_at(self.temperature)

    @classmethod
    def air(cls, temperature: float = _ROOM) -> Gas:
        """Dry air by the U.S. Standard Atmosphere 1976, eq. (51) [3].

        mu = 1.458e-6 T^(3/2) / (T + 110.4) [Pa s], written here with T_ref = 273.15 K
        (mu_ref = 1.7162e-5 Pa s). It lies 0.3 to 1.1 % below the reference correlation of
        Lemmon and Jacobsen (Int. J. Thermophys. 25 (2004) 21-69) at 1 atm from 250 to
        450 K (1.846e-5 against 1.854e-5 Pa s at 300 K).

        Parameters
        ----------
        temperature : float
            Film temperature [K] (default 20 C).
        """
        S, T0 = 110.4, 273.15
        return cls("air", 1.458e-6 * T0**1.5 / (T0 + S), T0, S, temperature)

    @classmethod
    def helium(cls, temperature: float = _ROOM) -> Gas:
        """Helium-4: Sutherland constants fitted to the NIST correlation [4].

        mu_ref = 1.8669e-5 Pa s at T_ref = 273.15 K and S = 77.38 K, a least-squares fit
        (relative error) of the viscosity at 101325 Pa of Arp, McCarty and Friend (1998)
        as evaluated by CoolProp 8.1 from 250 to 450 K: within 0.6 % there
        (1.9959e-5 against 1.9930e-5 Pa s at 300 K). (The often quoted S = 79.4 K,
        mu = 1.87e-5 Pa s at 273 K agrees with it to 0.5 % over the same range.)

        Parameters
        ----------
        temperature : float
            Film temperature [K] (default 20 C).
        """
        return cls("helium", 1.8669e-5, 273.15, 77.38, temperature)

    @classmethod
    def from_viscosity(cls, viscosity: float, name: str = "gas",
                       temperature: float = _ROOM) -> Gas:
        """A gas of constant dynamic viscosity [Pa s] (no temperature dependence)."""
        mu = _positive("gas viscosity", viscosity, "Pa s")
        return cls(name, mu, _positive("gas temperature", temperature, "K"), None,
                   temperature)
