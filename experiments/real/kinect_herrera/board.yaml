# The plane the toolbox's checkerboard is glued on, as a user who measured it would give it
# to the target search (extract --target-size): its outer width and height, m. Taken from the
# data: the 99 % extents of the depth points inside the toolbox's polygons in frames 8-13,
# where the whole plane is in view (0.91-0.96 x 0.51-0.56 m; the hand-drawn polygons sit
# slightly inside the edges).
target_size: [0.92, 0.56]
