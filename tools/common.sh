# Shared by the tools/ commands: where the out-of-tree catkin workspace lives and how to
# build it. ROS from Debian lives in /usr: put /usr/bin first so its python3 is the one used.
set -euo pipefail
export PATH="/usr/bin:/bin:$PATH"
PKG_DIR="$(cd "$(dirname "${BASH_SOURCE[0]}")/.." && pwd)"
WS="${WS:-$PKG_DIR/build/ws}"  # overridable: one workspace per concurrent build
export ROS_HOME="${ROS_HOME:-$PKG_DIR/build/ros_home}"
export ROS_LOG_DIR="${ROS_LOG_DIR:-$ROS_HOME/log}"
# Messages in C++ and Python only: nothing here reads the Lisp, EusLisp or JavaScript ones.
export ROS_LANG_DISABLE="${ROS_LANG_DISABLE-genlisp:geneus:gennodejs}"

install_deps() { bash "$PKG_DIR/tools/install_deps" "$@"; }

build_ws() {
  # The package in the workspace is a folder of links to the checkout's entries, never a link
  # to the checkout itself: that would put build/ inside its own source space, a loop that
  # rosrun's search and rospack's crawl both trip over.
  local src="$WS/src/assignment1" entry name
  mkdir -p "$src" "$ROS_HOME"
  find "$src" -maxdepth 1 -type l ! -exec test -e {} \; -delete
  for entry in "$PKG_DIR"/* "$PKG_DIR"/.ci; do
    name=$(basename "$entry")
    [ "$name" = build ] || [ ! -e "$entry" ] || ln -sfn "$entry" "$src/$name"
  done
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
