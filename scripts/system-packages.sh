#!/bin/sh
# Debian packages the tests need: Chromium (the report opened in a real browser), Pango
# (WeasyPrint's text layout for the PDF reports) and the PostgreSQL server (the job store
# tests start one on loopback, tests/postgres.py). Installs only what is missing.
set -e
missing=""
command -v chromium >/dev/null 2>&1 || missing="$missing chromium"
ldconfig -p | grep -q 'libpango-1.0.so' || missing="$missing libpango-1.0-0"
ldconfig -p | grep -q 'libpangoft2-1.0.so' || missing="$missing libpangoft2-1.0-0"
ls /usr/lib/postgresql/*/bin/initdb >/dev/null 2>&1 || missing="$missing postgresql"
[ -z "$missing" ] && exit 0
sudo=""
[ "$(id -u)" -ne 0 ] && sudo="sudo"
$sudo apt-get update -qq
DEBIAN_FRONTEND=noninteractive $sudo apt-get install -y -qq $missing
