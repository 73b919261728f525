name: w
urdf: missing.urdf
