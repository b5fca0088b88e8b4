# reference renderer (Embree)
