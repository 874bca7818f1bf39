# expect: status=2 message=expected a YAML map at the top of the file
- duration_s: 2
- subject: {height_m: 1.75}
