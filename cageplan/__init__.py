"""cageplan: certified caging verification with OMPL and FCL.

Heavy modules (OMPL, FCL, trimesh) are imported lazily by the modules that
need them, so ``cageplan --help`` stays fast.
"""

__version__ = "0.1.0"
