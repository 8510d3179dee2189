"""The mapper: a distribution of semantic maps from language and sensing (thesis §5.3)."""

from .core import Mapper

__all__ = ["Mapper"]
