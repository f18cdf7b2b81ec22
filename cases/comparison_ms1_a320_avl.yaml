# Comparison of the AVL-map PARSIFAL-MS1 with the AVL-map A320-200 ([Bianchi-MSc] §6.9 on the vortex-lattice
# model of both): the same certification analyses, ground effect from the AVL maps of each airplane.
# `tocert compare cases/comparison_ms1_a320_avl.yaml` writes reports/comparison_ms1_a320_avl/.
# The first case is the reference of every difference.
comparison:
  title: "PARSIFAL-MS1 PrandtlPlane against the Airbus A320-200, AVL ground-effect maps"
  cases:
    - {file: a320_200_avl.yaml, label: A320 (AVL)}
    - {file: prandtlplane_ms1_avl.yaml, label: MS1 (AVL)}
