"""Pure geometry: poses, shapes, meshes, convex decomposition (numpy/trimesh only)."""
