"""The belief-space policy: actions, features, belief moments, cost, imitation learning (thesis Ch. 3, 4, 6)."""

from .decision import Decision, Policy
from .model import Model, ModelError

__all__ = ["Decision", "Model", "ModelError", "Policy"]
