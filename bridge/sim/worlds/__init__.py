"""World generators: the thesis rooms, the office with its kitchen, office floors and their directions."""
