hand: hand.yaml
object: mug.obj
