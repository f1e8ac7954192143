"""corrugate: rail corrugation initiation and growth.

Implements, and extends, the model of Jin, Wen, Wang et al., "Effect of track irregularities on
initiation and evolution of rail corrugation", J. Sound Vib. 285 (2005) 121-148: a vertical
vehicle-track model gives the wheel-rail load, Kalker's transient rolling contact is solved at every
rolling step, the frictional work wears the rail, and the next passage runs over the worn rail.

SI units inside the package; the edges (YAML, CLI, stored files) carry units in their names.
"""

__version__ = "0.1.0"
