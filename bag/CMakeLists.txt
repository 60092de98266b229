# (duloc_bag: filled in by this module)
