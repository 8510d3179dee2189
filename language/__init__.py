"""Directions → extended spatial description clauses, annotations and behaviors."""
