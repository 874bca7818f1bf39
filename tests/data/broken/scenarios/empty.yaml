# expect: status=2 message=expected a YAML map at the top of the file
