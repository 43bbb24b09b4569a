#!/bin/sh
# Runs a command with a virtual X display, so that rt.window.ViewWindowTest runs instead of
# being skipped (without DISPLAY the JVM is headless and that test is skipped by assumption).
#
#   .ci/xvfb-test-setup.sh mvn -B test
#
# Installs Xvfb when missing (Debian/Ubuntu), starts it on :99 (or $RT_XVFB_DISPLAY) unless a
# server is already there, waits until it accepts clients, then runs the command with
# DISPLAY set. The server it started is stopped when the command ends; the command's exit
# status is returned.
n=${RT_XVFB_DISPLAY:-99}
if ! command -v Xvfb >/dev/null 2>&1; then
    apt-get update -qq && apt-get install -y -qq xvfb >/dev/null || { echo "xvfb-test-setup: cannot install xvfb" >&2; exit 3; }
fi
started=
if [ ! -e "/tmp/.X11-unix/X$n" ]; then
    Xvfb ":$n" -screen 0 1280x1024x24 -nolisten tcp >"/tmp/xvfb-$n.log" 2>&1 &
    started=$!
    i=0
    while [ ! -e "/tmp/.X11-unix/X$n" ]; do
        i=$((i + 1))
        if [ $i -gt 100 ] || ! kill -0 "$started" 2>/dev/null; then
            echo "xvfb-test-setup: Xvfb :$n did not start (see /tmp/xvfb-$n.log)" >&2
            exit 3
        fi
        sleep 0.1
    done
fi
DISPLAY=":$n" "$@"
status=$?
[ -n "$started" ] && kill "$started" 2>/dev/null
exit $status
