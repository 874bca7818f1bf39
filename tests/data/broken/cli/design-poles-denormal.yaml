# expect: status=2 in=- key=--poles message=outside the range a design accepts
# command: design --poles '-5e-324,-2,-3,-4'
