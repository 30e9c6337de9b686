# a box of tea: 6 x 6 x 10 cm, centred at the origin (graspgen make-object box box.obj --size 0.06 0.06 0.10)
mesh: box.obj
scale: 1.0
description: box 0.06 x 0.06 x 0.10 m, centred at the origin
