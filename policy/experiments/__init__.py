"""The thesis' tables and the benches that follow directions (Ch. 4, Ch. 7, the decision loop)."""
