"""Imitation learning: demonstration corpora, the expert, DAgger in belief space, training and evaluation (thesis Ch. 4, 6)."""
