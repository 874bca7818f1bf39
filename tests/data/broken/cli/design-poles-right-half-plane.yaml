# expect: status=2 in=- key=--poles message=not in the left half-plane
# command: design --poles '1,-2,-3,-4'
