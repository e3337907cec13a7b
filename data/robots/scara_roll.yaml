# The tool roll joint of a SCARA (not in the book's tables): a revolute joint about z.
name: scara_roll
description: SCARA tool roll joint about z
joints:
  - dh: {theta: 0, d: 0, a: 0, alpha: 0}
