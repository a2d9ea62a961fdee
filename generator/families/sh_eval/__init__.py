"""SH evaluation: the family (family.py), its lane form (lanes.py) and the Legendre factors both
share with the paper's rotation (legendre.py)."""
