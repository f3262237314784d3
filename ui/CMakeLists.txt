# Views (VTK), OSMesa headless renderer and Qt 6 widgets: see docs/rendering-on-debian.md.
# Filled in by the views work (issue 3).
