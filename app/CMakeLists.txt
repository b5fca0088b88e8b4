# filled in by the renderer work
