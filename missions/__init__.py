"""The bundled missions of the paper (charge, patrol1, patrol2, pickup, alarm)."""
