"""The single boundary contact of the restitution and stability benchmarks:
one 5 mm glass bead at 0.3 m/s, Hooke or Hertz with the stiffnesses below,
and the contact time of a configured restitution (Hooke closed form; Hertz
from the scale-free impact equation). Imported by bench/restitution and
bench/stress."""
from __future__ import annotations

import math

RADIUS, MASS, SPEED = 0.0025, 1.874e-4, 0.3
HOOKE_K, HERTZ_K = 1.0e5, 2.0e8


def hertz_scaled_contact_time(alpha: float, h: float = 1.0e-4) -> float:
    """Contact time of x'' = -x^1.5 - alpha x^0.25 x', x(0)=0, x'(0)=1 (RK4)."""
    def acc(x: float, v: float) -> float:
        x = max(x, 0.0)
        return -x ** 1.5 - alpha * x ** 0.25 * v
    x, v, t = 0.0, 1.0, 0.0
    while True:
        k1x, k1v = v, acc(x, v)
        k2x, k2v = v + 0.5 * h * k1v, acc(x + 0.5 * h * k1x, v + 0.5 * h * k1v)
        k3x, k3v = v + 0.5 * h * k2v, acc(x + 0.5 * h * k2x, v + 0.5 * h * k2v)
        k4x, k4v = v + h * k3v, acc(x + h * k3x, v + h * k3v)
        xn = x + h / 6 * (k1x + 2 * k2x + 2 * k3x + k4x)
        vn = v + h / 6 * (k1v + 2 * k2v + 2 * k3v + k4v)
        if t > 0 and xn <= 0:
            return t + h * x / (x - xn)
        x, v, t = xn, vn, t + h


def contact_time(law: str, e: float) -> float:
    """Contact with a flat wall (m_eff = m); the curvature of the walls
    changes a Hertz contact's time a little, not a Hooke one's."""
    log_e = math.log(e)
    if law == "hooke":
        return math.sqrt(math.pi ** 2 + log_e ** 2) / math.sqrt(HOOKE_K / MASS)
    alpha = -math.sqrt(5) * log_e / math.sqrt(math.pi ** 2 + log_e ** 2)
    k_hertz = HERTZ_K * math.sqrt(RADIUS)
    length = (MASS * SPEED ** 2 / k_hertz) ** 0.4
    return hertz_scaled_contact_time(alpha) * length / SPEED
