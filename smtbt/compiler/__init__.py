"""The two compilers of (mission, tree) pairs into a :class:`smtbt.system.System`."""
