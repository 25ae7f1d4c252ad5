# From the simulator in lockstep mode, on lockstep/tick/<node> (lockstep/tick/server for the node
# /server), one topic per participant: it is `node`'s turn at sim time
# `stamp`. Before acting, the participant waits until /clock has reached `stamp` and it has
# received, of each simulator topic it reads, as many messages as `counts` says were published.
# A tick at stamp zero is no turn: the simulator sends one as soon as the participant has
# subscribed, so that it knows the simulator's name (the publisher) and data topics from the start.
time stamp
string node
string[] topics   # resolved names, with
uint64[] counts   #   the number of messages the simulator has published on each so far
