# the paper's horse statuette (Debian package glmark2-data); arbitrary units, scaled to 20 cm
mesh: /usr/share/glmark2/models/horse.3ds
target_size: 0.20
description: horse statuette (7172 triangles, 24 non-manifold edges), largest side 0.20 m
