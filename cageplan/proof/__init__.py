"""Proven cages: a sound over-approximation of the object's free space (issue #15).

``prove_cage(scene, settings)`` answers ``PROVEN`` only when no escape exists: the
start's component of an outer approximation of the free configuration space
never reaches the escape query's far region. The modules:

- :mod:`~cageplan.proof.spheres`: inner spheres of a solid;
- :mod:`~cageplan.proof.cells`: rotation grids (cube-on-S², cube-on-S³, symmetry quotients) and translation boxes;
- :mod:`~cageplan.proof.obstacles`: distance bounds from boxes of points to the obstacles;
- :mod:`~cageplan.proof.classify`: the blocked / free / mixed test and its soundness;
- :mod:`~cageplan.proof.symmetry`: axial cores of a scene, for a proof over a half-plane of positions;
- :mod:`~cageplan.proof.flood`: adaptive cells and the lazy flood from the start;
- :mod:`~cageplan.proof.prove`: the entry point, settings and result; :class:`ProofChain` proves one object at
  a sequence of separations, each proof taking over the cells of the one before.
"""

from .prove import ProofChain, ProofOutcome, ProofResult, ProofSettings, central_ball, far_region, prove_cage

__all__ = ["ProofChain", "ProofOutcome", "ProofResult", "ProofSettings", "central_ball", "far_region", "prove_cage"]
