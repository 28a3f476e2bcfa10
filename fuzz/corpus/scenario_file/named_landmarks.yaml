base: paper_path
landmarks:
  - {id: A, color: red, x: 0.0, y: 0.0, z: 2.56}
  - {id: 2, color: yellow, x: 2.65, y: 0.0, z: 2.49, shape: square}
pairs: [[A, 2]]
