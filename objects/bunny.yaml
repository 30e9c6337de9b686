# the Stanford bunny (Debian package glmark2-data); arbitrary units, scaled to 15 cm
mesh: /usr/share/glmark2/models/bunny.obj
target_size: 0.15
description: Stanford bunny (69666 triangles, closed), largest side 0.15 m
