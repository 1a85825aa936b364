# Sourced by the analysis test scripts. need_tool BINARY PACKAGE...: installs
# the Debian packages when BINARY is missing (as root, or through sudo -n);
# otherwise exits 77, which ctest reports as skipped.
need_tool() {
  local bin=$1
  shift
  command -v "$bin" >/dev/null 2>&1 && return 0
  local apt=(apt-get install -y --no-install-recommends "$@")
  if [ "$(id -u)" = 0 ]; then :; elif sudo -n true 2>/dev/null; then apt=(sudo -n "${apt[@]}"); else
    echo "SKIP: $bin missing (package $*) and no root to install it"
    exit 77
  fi
  echo "installing $* for $bin"
  local update=(apt-get update)
  [ "${apt[0]}" = sudo ] && update=(sudo -n apt-get update)
  # A stale package list is the usual reason an install fails: update once, retry.
  DEBIAN_FRONTEND=noninteractive "${apt[@]}" >/dev/null 2>&1 ||
    { "${update[@]}" >/dev/null 2>&1; DEBIAN_FRONTEND=noninteractive "${apt[@]}" >/dev/null 2>&1; }
  command -v "$bin" >/dev/null 2>&1 || { echo "FAIL: could not install $*"; exit 1; }
}
