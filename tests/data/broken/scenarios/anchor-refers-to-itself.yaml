# expect: status=2 message=is used inside its own value
# An anchor used inside its own value: a node that contains itself (a crash before: stack overflow).
name: self
driver: &d
  again: *d
