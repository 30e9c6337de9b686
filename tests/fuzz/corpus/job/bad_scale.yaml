hand: h.yaml
object: o.obj
object_scale: 0
