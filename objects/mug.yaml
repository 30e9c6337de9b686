# a mug: outer radius 4 cm, height 10 cm, wall 6 mm, bottom 8 mm, bottom at z = 0, axis z, handle
# on +x whose hole (40 x 34 mm) lets a 13 mm fingertip through (graspgen make-object mug mug.obj).
# The handle is a second closed tube whose ends are sunk into the wall.
mesh: mug.obj
scale: 1.0
description: mug r 0.04 m, h 0.10 m with a handle on +x (hole 0.040 x 0.034 m)
