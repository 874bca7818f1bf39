# expect: status=2 in=- key=--table message=did you mean 'winter'?
# command: scale --height 1.75 --mass 70 --table wintr
