"""The bundled missions: the paper's five (charge, patrol1, patrol2, pickup, alarm), nav2's
leaves (nav2), and two BT.CPP missions that need memory or a decorator (measure, grasp)."""
