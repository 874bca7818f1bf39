# expect: status=2 in=- key=--poles message=beyond the range of a double
# command: design --poles '-5e400,-2,-3,-4'
