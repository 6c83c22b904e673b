calibs:
  0:
    sweeps:
    - curve: 0.1
      gibmag: 0.002
      gibphase: 1.5
      ogeemag: -0.3
      ogeephase: 0.8
      phase: 0.001
      tilt: -0.04
    - curve: 0.1
      gibmag: 0.002
      gibphase: 1.5
      ogeemag: -0.3
      ogeephase: 0.8
      phase: 0.002
      tilt: -0.03
    uid: 439041101
  1:
    sweeps:
    - curve: 0.1
      gibmag: 0.002
      gibphase: 1.5
      ogeemag: -0.3
      ogeephase: 0.8
      phase: 0.002
      tilt: -0.04
    - curve: 0.1
      gibmag: 0.002
      gibphase: 1.5
      ogeemag: -0.3
      ogeephase: 0.8
      phase: 0.004
      tilt: -0.03
    uid: 1584361601
geos:
  0:
    origin:
    - -2.0
    - 2.0
    - 2.5
    rotation:
    - - 0.0
      - -0.7071
      - 0.7071
    - - 1.0
      - 0.0
      - 0.0
    - - 0.0
      - 0.7071
      - 0.7071
  1:
    origin:
    - 2.0
    - -2.0
    - 2.5
    rotation:
    - - 0.0
      - 0.7071
      - -0.7071
    - - -1.0
      - 0.0
      - 0.0
    - - 0.0
      - 0.7071
      - 0.7071
systemType: 2
type: lighthouse_system_configuration
version: '1'
