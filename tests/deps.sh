#!/bin/sh
# Installs, through apt-get, the Debian packages choreo's build, tests and demo
# need, when one of them is missing. Needs root (or sudo) only when it installs.
set -e
packages="build-essential clang clang-format libclang-rt-dev libyaml-dev libcmocka-dev libpng-dev pkg-config povray parallel ffmpeg
imagemagick fonts-dejavu-core valgrind locales e2fsprogs rsync openssh-client openssh-server groff-base
python3-yaml slurm-wlm munge procps"
missing=""
for p in $packages; do
	dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" ||
		missing="$missing $p"
done
[ -z "$missing" ] && exit 0
echo "choreo: installing$missing" >&2
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq --no-install-recommends $missing >/dev/null
