name: none
convention: planar
joints: []
