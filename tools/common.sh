# Shared by the tools/ commands: where the out-of-tree catkin workspace lives and how to
# build it. ROS from Debian lives in /usr: put /usr/bin first so its python3 is the one used.
set -euo pipefail
export PATH="/usr/bin:/bin:$PATH"
PKG_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
WS="$PKG_DIR/build/ws"
export ROS_HOME="${ROS_HOME:-$PKG_DIR/build/ros_home}"
export ROS_LOG_DIR="${ROS_LOG_DIR:-$ROS_HOME/log}"

install_deps() { bash "$PKG_DIR/tools/install_deps"; }

build_ws() {
  mkdir -p "$WS/src" "$ROS_HOME"
  [ -L "$WS/src/assignment1" ] || ln -sfn ../../.. "$WS/src/assignment1"
  local jobs; jobs=$(nproc)
  catkin_make -C "$WS" -DPYTHON_EXECUTABLE=/usr/bin/python3 -DCMAKE_BUILD_TYPE=Release \
    -j"$jobs" "$@" >"$WS/build.log" 2>&1 || { tail -40 "$WS/build.log"; echo "build failed (full log: build/ws/build.log)"; return 1; }
}

source_ws() {
  set +u
  # shellcheck disable=SC1091
  source "$WS/devel/setup.bash"
  set -u
}
