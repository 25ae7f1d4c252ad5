"""assignment1's Python side: what the commands in scripts/ and the tests share.

The package's messages (assignment1.msg, .srv, .cfg) are generated beside it by catkin."""
