"""Planar points moved from one frame to another through tf: the tables a server reports, into
map (the client's second listing, the evaluation's scoring)."""
import time


def to_frame(tf_buffer, target, source, stamp, points, seconds=2.0):
    """`points` ((x, y) pairs in `source` at `stamp`; rospy.Time(0): the latest) in `target`,
    waiting up to `seconds` of wall time for the transform (sim time may stand still once no goal
    runs): (the points, "") or (None, why there is no transform)."""
    import PyKDL
    import tf2_ros
    deadline, t, why = time.time() + seconds, None, ""
    while t is None and time.time() < deadline:
        try:
            t = tf_buffer.lookup_transform(target, source, stamp).transform
        except tf2_ros.TransformException as e:
            why = str(e)
            time.sleep(0.05)
    if t is None:
        return None, why
    move = PyKDL.Frame(PyKDL.Rotation.Quaternion(t.rotation.x, t.rotation.y, t.rotation.z, t.rotation.w),
                       PyKDL.Vector(t.translation.x, t.translation.y, t.translation.z))
    return [(p.x(), p.y()) for p in (move * PyKDL.Vector(x, y, 0.0) for x, y in points)], ""
