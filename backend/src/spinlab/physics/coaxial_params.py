"""Parameters of two coaxial bodies of variable mass: inertia laws (3.1) and the rate ω of (3.2).

Body 1 (a spinning solid-rocket motor) loses mass during the burn, body 2 keeps its inertia.
All numerics of the coaxial paper take a :class:`CoaxialParameters`; it is validated once, when
it is built, so that every later function can trust it. The names of the fields are the names
the web layer uses (``a1``, ``delta_a``, ``sigma0_rad_s``, ...), and every rejection is a
:class:`~spinlab.parameter_checks.ParameterValueError` whose ``field`` is one of them.

The initial transverse motion is given either as the dimensionless amplitude ``g0`` = G(0) of
(3.2) or as the initial transverse rate √(p₂² + q₂²) in rad/s; the paper's example
("L₀ = 1.1 rad/s") is the second reading. Both are stored as the signed G(0), with
p₂(0) = ω G(0) sin s₀, q₂(0) = ω G(0) cos s₀, so that a transverse rate w with the sign
``transverse_rate_sign`` = ±1 gives p₂(0) = ±w sin s₀, q₂(0) = ±w cos s₀ (s₀ is the angle of
the transverse rate from Oy) and G(0) = ±w/ω. The sign matters: it decides whether the term
2L₀D/(1 + τ̄) of (4.5) adds to ⟨θ²⟩ or takes from it (see
:data:`~spinlab.physics.coaxial_presets.PAPER_L0_READING` for the paper's example).
"""

from __future__ import annotations

import math
from dataclasses import dataclass

import numpy as np

from spinlab.parameter_checks import (
    ParameterValueError,
    check_finite,
    check_nonnegative,
    check_positive,
)

__all__ = [
    "CentreOfMassShift",
    "CoaxialParameters",
    "ParameterValueError",
    "centre_of_mass_shift",
    "characteristic_rate",
    "coaxial_parameters",
]

#: |γ| must stay below this (rad): the kinematic equations (2.14) divide by cos γ.
GAMMA_LIMIT_RAD = 1.5

# Physical ranges of the inputs. They are wide (a cubesat's wheel to a launcher's upper
# stage), but finite: the products and quotients of the equations then stay far from overflow
# and underflow, and the work of an integration (nutation periods) is what the cost estimate
# counts, not arithmetic that runs away.
#: Moments of inertia A₁, A₂, C₁, C₂, kg·m².
MIN_INERTIA_KG_M2 = 1e-6
MAX_INERTIA_KG_M2 = 1e9
#: Burn time T, s: a millisecond to a little more than a day.
MIN_BURN_TIME_S = 1e-3
MAX_BURN_TIME_S = 1e5
#: |σ₀|, |r₀| and the transverse rate, rad/s (1e4 rad/s is 95,000 rpm).
MAX_RATE_RAD_S = 1e4
#: |ψ₀|, |s₀|, |φ₀|, |δ₀|, rad: one turn either way.
MAX_ANGLE_RAD = 2.0 * math.pi
#: |G(0)|: the closed forms need it small (3.7); at 10 the nutation angle already sweeps to
#: θ ≈ π, and the integration slows as G² (γ passes near the singularity of (2.14)).
MAX_G0 = 10.0
#: |M_δ|, N·m.
MAX_TORQUE_N_M = 1e6


def _check_within(name: str, value: float, lo: float, hi: float, unit: str) -> None:
    if not lo <= value <= hi:
        unit_text = f" {unit}" if unit else ""
        raise ParameterValueError(name, f"must lie in [{lo:g}, {hi:g}]{unit_text}, got {value!r}")


def characteristic_rate(
    a1: float, a2: float, c1: float, c2: float, sigma0: float, r0: float
) -> float:
    """Characteristic rate ω = (r₀(A₁ + A₂ − C₁ − C₂) − C₁σ₀)/(A₁ + A₂) of (3.2), in rad/s.

    With r₀ = 0 it is (4.7), ω = −C₁σ₀/A, negative for σ₀ > 0.
    """
    return (r0 * (a1 + a2 - c1 - c2) - c1 * sigma0) / (a1 + a2)


@dataclass(frozen=True)
class CoaxialParameters:
    """Inertias, burn and initial state of the coaxial system, in SI units (kg·m², s, rad).

    Build it with :func:`coaxial_parameters`, which validates every field; constructing it
    directly runs the same checks.

    Attributes
    ----------
    a1, c1 : float
        Equatorial and axial moments of inertia of body 1 at t = 0, kg·m².
    a2, c2 : float
        Equatorial and axial moments of inertia of body 2 (constant), kg·m².
    delta_a, delta_c : float
        Δ_A = A₁ − A₁f and Δ_C = C₁ − C₁f, the changes over the burn of the laws (3.1), kg·m².
        Positive for a burn that lowers the inertias; the final inertias must stay positive.
    burn_time_s : float
        Burn duration T, s.
    sigma0_rad_s, r0_rad_s : float
        Initial relative spin σ₀ = δ̇(0) of body 1 and axial rate r₂(0) = r₀ of body 2, rad/s.
    gamma0_rad, psi0_rad, phi0_rad, delta0_rad : float
        Initial angles γ, ψ, φ of (2.14) and relative angle δ, rad.
    g0 : float
        Signed dimensionless amplitude G(0) = L₀ of (3.2).
    s0_rad : float
        Initial phase F(0) = s₀ of (3.2), rad.
    m_delta_n_m : float
        Constant internal torque M_δ between the bodies, N·m (0 in the paper's §3–4).
    """

    a1: float
    a2: float
    c1: float
    c2: float
    delta_a: float
    delta_c: float
    burn_time_s: float
    sigma0_rad_s: float
    r0_rad_s: float
    gamma0_rad: float
    psi0_rad: float
    g0: float
    s0_rad: float
    phi0_rad: float = 0.0
    delta0_rad: float = 0.0
    m_delta_n_m: float = 0.0

    def __post_init__(self) -> None:
        # Coerce to float once so that later numerics never see ints, numpy scalars or bools.
        for name in ("a1", "a2", "c1", "c2", "burn_time_s"):
            object.__setattr__(self, name, check_positive(name, getattr(self, name)))
        for name in (
            "delta_a",
            "delta_c",
            "sigma0_rad_s",
            "r0_rad_s",
            "gamma0_rad",
            "psi0_rad",
            "g0",
            "s0_rad",
            "phi0_rad",
            "delta0_rad",
            "m_delta_n_m",
        ):
            object.__setattr__(self, name, check_finite(name, getattr(self, name)))
        for name in ("a1", "a2", "c1", "c2"):
            _check_within(name, getattr(self, name), MIN_INERTIA_KG_M2, MAX_INERTIA_KG_M2, "kg·m²")
        _check_within("burn_time_s", self.burn_time_s, MIN_BURN_TIME_S, MAX_BURN_TIME_S, "s")
        for name in ("sigma0_rad_s", "r0_rad_s"):
            _check_within(name, getattr(self, name), -MAX_RATE_RAD_S, MAX_RATE_RAD_S, "rad/s")
        for name in ("psi0_rad", "s0_rad", "phi0_rad", "delta0_rad"):
            _check_within(name, getattr(self, name), -MAX_ANGLE_RAD, MAX_ANGLE_RAD, "rad")
        _check_within("g0", self.g0, -MAX_G0, MAX_G0, "")
        _check_within("m_delta_n_m", self.m_delta_n_m, -MAX_TORQUE_N_M, MAX_TORQUE_N_M, "N·m")
        # A burn that adds inertia is allowed (Δ < 0), up to doubling it: |Δ_A| < A₁ and
        # |Δ_C| < C₁, so that A₁(t), C₁(t) stay within a factor two of their start.
        if not abs(self.delta_a) < self.a1:
            raise ParameterValueError(
                "delta_a", f"|Δ_A| must be below A₁ = {self.a1:g} kg·m², got {self.delta_a:g}"
            )
        if not abs(self.delta_c) < self.c1:
            raise ParameterValueError(
                "delta_c", f"|Δ_C| must be below C₁ = {self.c1:g} kg·m², got {self.delta_c:g}"
            )
        if self.a1 - self.delta_a <= 0.0:
            raise ParameterValueError(
                "delta_a",
                f"the final inertia A₁ − Δ_A = {self.a1 - self.delta_a:g} kg·m² must stay "
                "positive (condition (4.2))",
            )
        if self.c1 - self.delta_c <= 0.0:
            raise ParameterValueError(
                "delta_c",
                f"the final inertia C₁ − Δ_C = {self.c1 - self.delta_c:g} kg·m² must stay "
                "positive (condition (4.2))",
            )
        if abs(self.gamma0_rad) >= GAMMA_LIMIT_RAD:
            raise ParameterValueError(
                "gamma0_rad",
                f"|γ(0)| must be below {GAMMA_LIMIT_RAD:g} rad: the angles (2.14) are singular "
                "at |γ| = π/2",
            )
        if self.omega == 0.0:
            raise ParameterValueError(
                "sigma0_rad_s",
                "the characteristic rate ω of (3.2) is zero, so the amplitude G is undefined",
            )

    @property
    def a_total(self) -> float:
        """A = A₁ + A₂, the initial equatorial inertia of the system (3.3), kg·m²."""
        return self.a1 + self.a2

    @property
    def omega(self) -> float:
        """Characteristic rate ω of (3.2), rad/s."""
        return characteristic_rate(
            self.a1, self.a2, self.c1, self.c2, self.sigma0_rad_s, self.r0_rad_s
        )

    @property
    def a_rate(self) -> float:
        """a = Δ_A/T of the linear law (3.1), kg·m²/s."""
        return self.delta_a / self.burn_time_s

    @property
    def c_rate(self) -> float:
        """c = Δ_C/T of the linear law (3.1), kg·m²/s."""
        return self.delta_c / self.burn_time_s

    @property
    def transverse_rate_rad_s(self) -> float:
        """Initial transverse rate √(p₂² + q₂²) = |ω G(0)|, rad/s."""
        return abs(self.omega * self.g0)

    @property
    def p2_0(self) -> float:
        """p₂(0) = ω G(0) sin s₀ of (3.2), rad/s."""
        return self.omega * self.g0 * math.sin(self.s0_rad)

    @property
    def q2_0(self) -> float:
        """q₂(0) = ω G(0) cos s₀ of (3.2), rad/s."""
        return self.omega * self.g0 * math.cos(self.s0_rad)


def coaxial_parameters(
    *,
    a1: float,
    a2: float,
    c1: float,
    c2: float,
    delta_a: float,
    delta_c: float,
    burn_time_s: float,
    sigma0_rad_s: float,
    gamma0_rad: float,
    psi0_rad: float,
    r0_rad_s: float = 0.0,
    transverse_rate_rad_s: float | None = None,
    transverse_rate_sign: int = 1,
    g0: float | None = None,
    s0_rad: float = 0.0,
    phi0_rad: float = 0.0,
    delta0_rad: float = 0.0,
    m_delta_n_m: float = 0.0,
) -> CoaxialParameters:
    """Validated :class:`CoaxialParameters` from the inputs a user gives.

    Exactly one of ``transverse_rate_rad_s`` (√(p₂² + q₂²) at t = 0, rad/s, ≥ 0) and ``g0``
    (the signed G(0) of (3.2)) must be given. A transverse rate w with ``transverse_rate_sign``
    ±1 is stored as G(0) = ±w/ω, so that p₂(0) = ±w sin s₀ and q₂(0) = ±w cos s₀ whatever the
    sign of ω; with ``g0`` the sign is G(0)'s own and ``transverse_rate_sign`` must stay 1.

    Raises
    ------
    ParameterValueError
        With ``field`` naming the first offending input.
    """
    if (transverse_rate_rad_s is None) == (g0 is None):
        raise ParameterValueError(
            "transverse_rate_rad_s",
            "give exactly one of transverse_rate_rad_s (rad/s) and g0 (dimensionless G(0))",
        )
    for name, value in (("a1", a1), ("a2", a2), ("c1", c1), ("c2", c2)):
        check_positive(name, value)
    sigma0 = check_finite("sigma0_rad_s", sigma0_rad_s)
    r0 = check_finite("r0_rad_s", r0_rad_s)
    omega = characteristic_rate(a1, a2, c1, c2, sigma0, r0)
    if omega == 0.0:
        raise ParameterValueError(
            "sigma0_rad_s",
            "the characteristic rate omega of (3.2) is zero, so the amplitude G is undefined",
        )
    if isinstance(transverse_rate_sign, bool) or transverse_rate_sign not in (1, -1):
        raise ParameterValueError(
            "transverse_rate_sign", f"must be 1 or -1, got {transverse_rate_sign!r}"
        )
    if transverse_rate_rad_s is not None:
        rate = check_nonnegative("transverse_rate_rad_s", transverse_rate_rad_s)
        _check_within("transverse_rate_rad_s", rate, 0.0, MAX_RATE_RAD_S, "rad/s")
        g = transverse_rate_sign * rate / omega
        if not abs(g) <= MAX_G0:
            raise ParameterValueError(
                "transverse_rate_rad_s",
                f"{rate!r} rad/s is |G(0)| = {abs(g):.4g} times |ω| = {abs(omega):.4g} rad/s; "
                f"|G(0)| must not exceed {MAX_G0:g}",
            )
    else:
        assert g0 is not None
        if transverse_rate_sign != 1:
            raise ParameterValueError(
                "transverse_rate_sign",
                "g0 carries its own sign; transverse_rate_sign applies to transverse_rate_rad_s",
            )
        g = check_finite("g0", g0)
    return CoaxialParameters(
        a1=a1,
        a2=a2,
        c1=c1,
        c2=c2,
        delta_a=delta_a,
        delta_c=delta_c,
        burn_time_s=burn_time_s,
        sigma0_rad_s=sigma0,
        r0_rad_s=r0,
        gamma0_rad=gamma0_rad,
        psi0_rad=psi0_rad,
        g0=g,
        s0_rad=s0_rad,
        phi0_rad=phi0_rad,
        delta0_rad=delta0_rad,
        m_delta_n_m=m_delta_n_m,
    )


@dataclass(frozen=True)
class CentreOfMassShift:
    """Mass and centre-of-mass offset of the system during the burn, the term mρ_C² of (2.12).

    The origin O of OXYZ is the initial centre of mass (§1), so ρ_C(0) = 0; the mass and the
    offset along the common axis change linearly over the burn, as for the inertias (3.1):
    m(t) = m₀ + (m_f − m₀)t/T, ρ_C(t) = ρ_Cf t/T. Validated when built.

    Attributes
    ----------
    mass0_kg, mass_final_kg : float
        m₀ and m_f, kg (> 0).
    rho_c_final_m : float
        ρ_Cf = ρ_C(T), m (either sign; only ρ_C² enters (2.12)). 0 gives (2.15) exactly.
    """

    mass0_kg: float
    mass_final_kg: float
    rho_c_final_m: float

    def __post_init__(self) -> None:
        for name in ("mass0_kg", "mass_final_kg"):
            object.__setattr__(self, name, check_positive(name, getattr(self, name)))
        object.__setattr__(self, "rho_c_final_m", check_finite("rho_c_final_m", self.rho_c_final_m))

    def m_rho_c2(self, t_s: float, burn_time_s: float) -> float:
        """m(t)ρ_C²(t), kg·m², at time t of a burn of length T."""
        s = t_s / burn_time_s
        return (self.mass0_kg + (self.mass_final_kg - self.mass0_kg) * s) * (
            self.rho_c_final_m * s
        ) ** 2

    def check_against(self, params: CoaxialParameters) -> None:
        """Raise unless A₃(t) − m(t)ρ_C²(t) > 0 over the burn (the reduced inertia of (2.12)).

        The reduced inertia is a cubic in t; it is checked on 1001 points of [0, T] and at
        the stationary points inside.
        """
        t_burn = params.burn_time_s
        da, a_total = params.delta_a, params.a_total
        m0, dm, rho2 = self.mass0_kg, self.mass_final_kg - self.mass0_kg, self.rho_c_final_m**2
        # A₃ − mρ² in s = t/T: A − Δ_A s − ρ²(m₀ s² + Δm s³); its derivative's roots in (0, 1)
        stationary: list[float] = []
        if rho2 > 0.0:
            roots = np.roots([-3.0 * rho2 * dm, -2.0 * rho2 * m0, -da])
            stationary = [float(r.real) for r in roots if abs(r.imag) < 1e-12]
        s_all = np.concatenate([np.linspace(0.0, 1.0, 1001), stationary])
        s_all = s_all[(s_all >= 0.0) & (s_all <= 1.0)]
        reduced = a_total - da * s_all - rho2 * (m0 * s_all**2 + dm * s_all**3)
        worst = int(np.argmin(reduced))
        if reduced[worst] <= 0.0:
            raise ParameterValueError(
                "rho_c_final_m",
                f"A3(t) - m(t)*rho_C(t)^2 must stay positive over the burn (2.12); it is "
                f"{reduced[worst]:.6g} kg·m² at t = {s_all[worst] * t_burn:.6g} s",
            )


def centre_of_mass_shift(
    *, mass0_kg: float, mass_final_kg: float, rho_c_final_m: float
) -> CentreOfMassShift:
    """Validated :class:`CentreOfMassShift` (initial and final mass, final offset ρ_C(T))."""
    return CentreOfMassShift(mass0_kg, mass_final_kg, rho_c_final_m)
