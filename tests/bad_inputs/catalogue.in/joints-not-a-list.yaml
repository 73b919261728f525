name: wrong
convention: dh
joints: 5
