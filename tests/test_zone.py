"""Geometry of the first-order zone (cartilage.zone) against sympy and brute-force quadrature."""

import numpy as np
import pytest
import sympy as sp
from scipy.integrate import quad

from cartilage import zone
from cartilage.moments import A


def test_radial_integral_on_the_boundary_root():
    u, g, U = sp.symbols("u g U", positive=True)
    full = sp.integrate((1 - u + g * u**2) ** 2, (u, 0, U))
    on_root = sp.expand(full.subs(g, (U - 1) / U**2))  # g U^2 = U - 1 on the boundary
    assert sp.simplify(on_root - U * (16 - 7 * U + U**2) / 30) == 0


def test_integral_and_moments_reduce_to_the_ellipse_at_eps_zero():
    beta = 0.7
    assert zone.integral_p(beta, np.zeros(3)) == pytest.approx(np.pi / (3 * beta), rel=1e-14)
    for k, l in [(0, 0), (1, 0), (1, 1), (1, 2), (0, 2)]:
        assert zone.moment(k, l, 1.3**2, beta, np.zeros(3), 0.6, 0.8) == pytest.approx(A(k, l, 1.3, beta, 0.6, 0.8),
                                                                                        rel=1e-13)


@pytest.mark.parametrize("beta, epsA", [(0.7, [0.05, -0.03, 0.02]), (0.3, [0.02, -0.004, 0.0005])])
def test_integral_over_the_perturbed_zone_against_polar_quadrature(beta, epsA):
    epsA = np.array(epsA)

    def ray(phi):  # physical polar angle, scaled coordinates xi
        c, s = np.cos(phi), np.sin(phi)
        alpha = c * c + beta * beta * s * s
        gam = epsA[0] * c**4 + epsA[1] * c * c * s * s + epsA[2] * s**4
        U = (alpha - np.sqrt(alpha * alpha - 4 * gam)) / (2 * gam)
        return quad(lambda r: (1 - alpha * r * r + gam * r**4) ** 2 * r, 0, np.sqrt(U), epsabs=1e-15)[0]

    expected = quad(ray, 0, 2 * np.pi, limit=400, epsabs=1e-14)[0]
    assert zone.integral_p(beta, epsA) == pytest.approx(expected, rel=1e-11)


def test_unbounded_zone_is_reported():
    with pytest.raises(zone.ValidityError, match=r"unbounded at t = 1.5: .*4 gamma = .* >= 1"):
        zone.integral_p(0.7, np.array([0.3, 0.0, 0.0]), when=1.5)
