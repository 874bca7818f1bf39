# expect: status=2 in=- key=--mass message=BMI
# command: scale --height 1.5 --mass 200
