# a ball: radius 4 cm, icosphere with 5120 faces (graspgen make-object sphere sphere.obj --radius 0.04 --subdivisions 4)
mesh: sphere.obj
scale: 1.0
description: sphere r 0.04 m (icosphere, 4 subdivisions), centred at the origin
