"""The live operator console (`langmap console`): the belief drawn in a browser, directions sent from it."""
