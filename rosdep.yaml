# rosdep keys of the system libraries and tools that package.xml declares, as Debian 12 names
# them. Debian's python3-rosdep2 resolves the ROS packages' keys (roscpp, tf2_ros, ...) from the
# file it ships (/usr/share/python3-rosdep2/debian.yaml); the rest come from rosdistro's
# rosdep/base.yaml and python.yaml, which are on the web. This file maps those keys, under the
# same names, so that `rosdep install --from-paths . --ignore-src` works offline
# (doc/tests.md, "Dependencies"). Keys of this file's own are marked.

# build
build-essential:  # this file's own name: rosdep's web sources may not have it
  debian: [build-essential]
bullet:
  debian: [libbullet-dev]
eigen:
  debian: [libeigen3-dev]
yaml-cpp:
  debian: [libyaml-cpp-dev]
libopencv-dev:
  debian: [libopencv-dev]
pkg-config:
  debian: [pkg-config]
python3-setuptools:
  debian: [python3-setuptools]
benchmark:
  debian: [libbenchmark-dev]

# run
python3-rospkg:
  debian: [python3-rospkg]
python3-pykdl:
  debian: [python3-pykdl]
python3-yaml:
  debian: [python3-yaml]
python3-matplotlib:
  debian: [python3-matplotlib]
# this file's own names (rosdep's web sources may not have them): Dask's distributed scheduler
# and workers, and the serializer its tasks use
python3-distributed:
  debian: [python3-distributed]
python3-cloudpickle:
  debian: [python3-cloudpickle]

# test
gtest:
  debian: [libgtest-dev]
python3-nose:
  debian: [python3-nose]
python3-catkin-lint:
  debian: [catkin-lint]
clang-format:
  debian: [clang-format]
