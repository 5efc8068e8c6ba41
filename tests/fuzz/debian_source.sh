# Sourced by tests/fuzz/build_openexr.sh and build_libjpeg.sh, which build one of Debian 12's
# libraries from its source package with the fuzz build's instrumentation.

# debian_dev_is WHO DEV_PACKAGE VERSION: whether DEV_PACKAGE is installed at upstream
# VERSION (an epoch and the Debian revision aside); if not, says so and returns 1: the fuzz
# build then links Debian's own library (its headers must match what is linked).
debian_dev_is() {
  local who=$1 dev=$2 version=$3 installed
  installed=$(dpkg-query -W -f='${Version}' "$dev" 2>/dev/null || true)
  case "${installed#*:}" in
    "$version"-*) return 0 ;;
  esac
  echo "$who: $dev is '${installed:-not installed}', not $version: fuzzing with Debian's own" >&2
  return 1
}

# debian_source WHO POOL_DIR TARBALL SHA256 WORK: downloads POOL_DIR/TARBALL from
# deb.debian.org into WORK unless it is there already, checks its SHA-256 (the one the
# package's .dsc lists) and unpacks it in WORK; returns 1, saying why, if that fails.
debian_source() {
  local who=$1 pool=$2 tarball=$3 sha256=$4 work=$5
  mkdir -p "$work"
  if ! echo "$sha256  $work/$tarball" | sha256sum -c --status 2>/dev/null; then
    curl -fsSL -o "$work/$tarball" "http://deb.debian.org/debian/pool/main/$pool/$tarball" || return 1
    echo "$sha256  $work/$tarball" | sha256sum -c --status || { echo "$who: $work/$tarball: wrong SHA-256" >&2; return 1; }
  fi
  tar -xzf "$work/$tarball" -C "$work"
}
