# From a lockstep participant to the simulator (topic lockstep/report): sent after each of its
# turns and after each message it received from another participant. The simulator advances
# sim time only when every participant due has reported the turn done and every message a
# participant sent has been received by every other one that reads its topic.
string node          # the participant's node name
string incarnation   # differs each time the node starts: a restarted node joins afresh
string publisher     # the caller id its messages carry; empty: `node`. Participants hosted in
                     #   one process all carry the process's, and are counted together
uint64 seq           # counts this incarnation's reports; a repeated report keeps its number
time done            # the instant of its last finished turn
time next            # its next turn is at the first instant >= next (after `done`); zero: none
string[] wake_topics # it also takes a turn at each instant the simulator publishes on these
string[] sent_topics # the topics it publishes on that others read, with
uint64[] sent_counts #   the number of messages it has published on each since it started
string[] input_topics        # the topics it reads from other participants (or the simulator)
string[] received_topics     # what it has received and handled: per topic
string[] received_publishers #   and publishing node,
uint64[] received_counts     #   how many messages
