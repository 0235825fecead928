# expect: contact.materials: required key missing
dimension: 2
domain:
  min: [-0.2, -0.2]
  max: [1.2, 1.2]
particles:
  spacing: 0.05
time:
  end: 0.1
contact:  # <- error
  friction: 0.1
geometry:
  fluid:
    - min: [0, 0]
      max: [0.5, 0.5]
