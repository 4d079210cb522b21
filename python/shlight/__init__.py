"""shlight: spherical-harmonic lighting end to end, numpy in and out.

Real SH basis and rotation, projection of light probes with exact solid angles, windows against
ringing, irradiance (Ramamoorthi & Hanrahan 2001), analytic lights, image I/O, meshes, PRT bakes
(Sloan, Kautz & Snyder 2002) and relighting, SH reflection maps (Ramamoorthi & Hanrahan 2002),
renders and comparisons. A thin layer over the Rust library: the same code as the ``shlight``
command line, with the same messages in its exceptions.

Conventions (docs/conventions.md): right-handed frame with +y up; real orthonormal SH without the
Condon-Shortley phase, index ``i = l*(l+1) + m``; coefficient arrays of shape
``((lmax+1)**2, channels)`` (or ``((lmax+1)**2,)`` for one channel), float64; rotations turn the
environment (a light at direction d moves to R d). See docs/python.md.
"""
from ._shlight import *  # noqa: F401,F403
from ._shlight import __version__  # noqa: F401
