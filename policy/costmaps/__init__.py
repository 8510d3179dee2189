"""Cost maps for path constraints and navigation modes (thesis Ch. 8): features, planner, learning."""
