# expect: status=2 in=- key=--poles message=imaginary part within
# command: design --poles '-5+-1e200i,-10+-2i'
