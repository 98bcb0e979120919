"""A Gaussian-process surrogate of the full-simulation severity, with exact derivatives.

The contact severity of a design with wellbore contact is rough: neighbouring stabilizer
positions 0.25 m apart can differ by 2x as the whirl regime changes (an independent FE
transient shows the same jumps), so neither its pathwise derivative nor a contact-free
proxy ranks designs inside a contact band. What the optimizer descends instead is a
Gaussian process fitted to full simulations: its mean is the smooth trend of the severity
(the regime jumps that no nearby design follows are its white-noise part) and its
standard deviation says where the trend is still unknown.

Kernel: constant x Matern 5/2 with one length scale per design coordinate, plus white
noise; hyperparameters by maximum marginal likelihood (scikit-learn). The mean and
standard deviation are then written as CasADi expressions of the unit design coordinates
(the fitted GP enters as a parameter vector, so one IPOPT problem serves every refit), and
IPOPT gets their exact derivatives.
"""

from __future__ import annotations

import warnings
from dataclasses import dataclass

import casadi as ca
import numpy as np
from sklearn.exceptions import ConvergenceWarning
from sklearn.gaussian_process import GaussianProcessRegressor
from sklearn.gaussian_process.kernels import ConstantKernel, Matern, WhiteKernel

RESTARTS = 2  # extra starts of the marginal-likelihood fit
SQRT5 = np.sqrt(5.0)
SHIFT = 1e-12  # under square roots: finite derivatives at zero distance and variance


@dataclass(frozen=True)
class Surrogate:
    """A fitted GP over unit coordinates: training designs, weights and hyperparameters.

    mean(z) = shift + scale k(z)' alpha, std(z) = scale sqrt(signal - k(z)' K^-1 k(z)),
    k(z) = signal * matern(z, Z) over the training designs Z.
    """

    points: np.ndarray  # training designs, n x d
    alpha: np.ndarray  # K^-1 (normalised values), n
    inverse: np.ndarray  # K^-1, n x n
    length_scales: np.ndarray  # d
    signal: float  # normalised signal variance
    shift: float  # mean of the training values
    scale: float  # standard deviation of the training values

    def predict(self, z: np.ndarray) -> tuple[float, float]:
        """Mean and standard deviation at one design z (numpy)."""
        k = self.signal * _matern_np(np.asarray(z, dtype=float), self.points, self.length_scales)
        variance = max(self.signal - k @ self.inverse @ k, 0.0) + SHIFT
        mean = self.shift + self.scale * k @ self.alpha
        return float(mean), float(self.scale * np.sqrt(variance))

    def parameters(self, capacity: int) -> np.ndarray:
        """Everything `expressions` needs, padded to `capacity` training designs."""
        n, d = self.points.shape
        points = np.zeros((capacity, d))
        points[:n] = self.points
        alpha = np.zeros(capacity)
        alpha[:n] = self.alpha
        inverse = np.zeros((capacity, capacity))
        inverse[:n, :n] = self.inverse
        return np.concatenate(
            [
                points.ravel(order="F"),
                alpha,
                inverse.ravel(order="F"),
                self.length_scales,
                [self.signal, self.shift, self.scale],
            ]
        )


def parameter_count(capacity: int, dimension: int) -> int:
    return capacity * dimension + capacity + capacity**2 + dimension + 3


def expressions(z, params, capacity: int):
    """Mean and standard deviation (CasADi) at z of the GP packed in `params`: one IPOPT
    problem serves every refit (padded designs have zero weight)."""
    d = z.shape[0]
    at = 0

    def take(size):
        nonlocal at
        block = params[at : at + size]
        at += size
        return block

    points = ca.reshape(take(capacity * d), capacity, d)
    alpha = take(capacity)
    inverse = ca.reshape(take(capacity**2), capacity, capacity)
    scales = take(d)
    signal, shift, scale = take(1), take(1), take(1)
    diff = (ca.repmat(z.T, capacity, 1) - points) / ca.repmat(scales.T, capacity, 1)
    r = ca.sqrt(ca.sum2(diff**2) + SHIFT)  # the shift keeps the derivative finite at r = 0
    k = signal * (1 + SQRT5 * r + 5.0 / 3.0 * r**2) * ca.exp(-SQRT5 * r)
    mean = shift + scale * ca.dot(k, alpha)
    variance = signal - ca.bilin(inverse, k, k)
    return mean, scale * ca.sqrt(ca.fmax(variance, 0) + SHIFT)


def _matern_np(z: np.ndarray, points: np.ndarray, scales: np.ndarray) -> np.ndarray:
    r = np.sqrt((((z[None, :] - points) / scales[None, :]) ** 2).sum(axis=1) + SHIFT)
    return (1 + SQRT5 * r + 5.0 / 3.0 * r**2) * np.exp(-SQRT5 * r)


def fit(z: np.ndarray, y: np.ndarray, seed: int = 0) -> Surrogate:
    """Fit the GP to designs z (n x d, unit coordinates) and values y (n)."""
    d = z.shape[1]
    kernel = ConstantKernel(1.0, (1e-3, 1e3)) * Matern(
        length_scale=np.full(d, 0.3), length_scale_bounds=(0.02, 10.0), nu=2.5
    ) + WhiteKernel(1e-2, (1e-6, 1.0))
    gp = GaussianProcessRegressor(
        kernel, normalize_y=True, n_restarts_optimizer=RESTARTS, random_state=seed
    )
    with warnings.catch_warnings():  # a length scale at its bound: that axis hardly matters
        warnings.simplefilter("ignore", ConvergenceWarning)
        gp.fit(z, y)
    product = gp.kernel_.k1
    shift, scale = float(np.mean(y)), float(np.std(y)) or 1.0
    gram = gp.kernel_(z)  # signal * matern(Z, Z) + noise I, in normalised units
    inverse = np.linalg.inv(gram)
    return Surrogate(
        points=np.array(z, dtype=float),
        alpha=inverse @ ((y - shift) / scale),
        inverse=inverse,
        length_scales=np.atleast_1d(product.k2.length_scale).astype(float),
        signal=float(product.k1.constant_value),
        shift=shift,
        scale=scale,
    )
