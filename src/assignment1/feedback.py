"""The mission's feedback texts, as the server sends them (include/assignment1/mission/mission.h,
where they are defined; test/python/test_feedback.py fails when the two differ)."""

# The report's six lines, word for word, in the order they are sent.
STARTED_LAW = "The robot started moving using the motion control law"
CORRIDOR_END = "The robot has reached the end of the corridor"
STARTED_MOVE_BASE = "The robot started moving using move_base"
ARRIVED = "The robot has arrived at the goal location and it stopped"
STARTING_DETECTION = "The robot is starting the detection of the obstacles"
FINISHED_DETECTION = "The robot has finished the detection of the obstacles"
FIXED = [STARTED_LAW, CORRIDOR_END, STARTED_MOVE_BASE, ARRIVED, STARTING_DETECTION, FINISHED_DETECTION]

# Lines that report progress rather than a stage: they come and go with timing and the route.
CORRIDOR_PROGRESS_PREFIX = "In the corridor: "
DISTANCE_PREFIX = "Distance to Pose_B: "


def is_progress(line):
    """A progress line ("In the corridor: ...", "Distance to Pose_B: ..."), not one of the six."""
    return line.startswith(CORRIDOR_PROGRESS_PREFIX) or line.startswith(DISTANCE_PREFIX)


def expected(law):
    """The six lines a successful goal sends, without the corridor's two when it goes without the law."""
    return list(FIXED) if law else FIXED[2:]
