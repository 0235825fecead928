# expect: bodies.0.shape.size: not a key of a 'sphere' shape (it takes: type, radius)
dimension: 2
domain:
  min: [-0.2, -0.2]
  max: [1.2, 1.2]
particles:
  spacing: 0.05
time:
  end: 0.1
geometry:
  fluid:
    - min: [0, 0]
      max: [0.5, 0.5]
bodies:
  - name: b
    shape: {type: sphere, radius: 0.05, size: [0.1, 0.1]}  # <- error
    density: 500
    position: [0.8, 0.8]
