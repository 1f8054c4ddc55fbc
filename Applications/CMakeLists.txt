# Applications: thin mains over the VTK classes.
