# expect: status=2 in=- key=--poles message=outside the range a design accepts
# command: design --poles '-1e300,-2,-3,-4'
