# expect: status=2 message=is used inside its own value
# A list that contains itself.
name: self-list
setpoint: &s
  speed: [*s]
