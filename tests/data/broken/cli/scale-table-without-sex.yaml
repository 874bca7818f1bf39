# expect: status=2 in=- key=--sex message=has no data for female subjects
# command: scale --height 1.75 --mass 70 --sex female --table zatsiorsky
