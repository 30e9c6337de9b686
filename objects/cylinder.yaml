# a can: radius 3.5 cm, height 12 cm, axis z, centred (graspgen make-object cylinder cylinder.obj --radius 0.035 --height 0.12 --segments 64)
mesh: cylinder.obj
scale: 1.0
description: cylinder r 0.035 m, h 0.12 m, axis z, centred at the origin
