name: two
fps: 25
frames: 55555555555555555555555555555555555555555555555555555555555555555555555555552
rooi: {x: [-2, 3], y: [-2, 2], ceiling_z: 2.6}
landmarks:
  - {id: 1, color: red, x: 0, y: 0, z: 2.56, shape: disc, size: 0.2}
  - {id: 2, color: yellow, x: 2.65, y: 0, z: 2.49, shape: square, size: 0.2, angle_deg: 10, yuv: [120, 60, 130]}
pairs: [[1, 2]]
trajectory:
  Smooth: true
  waypoints:
    - {xa: 2, flicker: 0.01, occluders: [{sh.3, z: 1.5, from: [0, 0], to: [1, 0], t0: 0, t1: 1}]}
