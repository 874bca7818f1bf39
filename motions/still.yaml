# The driver keeps the reference posture on the vehicle (no joint moves): the paper's category A
# ("driver standing still"), but with the segmented driver's passive joints free to respond.
description: Driver holds the reference posture
joints: {}
