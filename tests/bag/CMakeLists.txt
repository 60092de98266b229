# (filled in by this module)
