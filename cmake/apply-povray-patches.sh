#!/usr/bin/env bash
# Apply povray-patches/series to POV-Ray's source.
#
#   apply-povray-patches.sh --check PRISTINE PATCHES   apply to a fresh scratch copy, then discard
#   apply-povray-patches.sh PRISTINE WORK PATCHES      bring WORK to pristine + series
#
# Every patch is applied, in series order, to fresh copies of the pristine files it touches, in a
# staging folder. Only files whose patched content differs from what WORK holds are copied into
# WORK, so make rebuilds just what depends on them; files a previous series touched and the new
# one does not are restored from PRISTINE. A patch that does not apply stops everything with the
# patch's name and the failing hunks; WORK is then left as it was.
set -euo pipefail

die() { echo "apply-povray-patches: $*" >&2; exit 1; }

check_only=0
if [ "${1:-}" = "--check" ]; then check_only=1; shift; fi
if [ $check_only -eq 1 ]; then
  [ $# -eq 2 ] || die "usage: apply-povray-patches.sh --check PRISTINE PATCHES"
  pristine=$1; patches=$2; work=""
else
  [ $# -eq 3 ] || die "usage: apply-povray-patches.sh PRISTINE WORK PATCHES"
  pristine=$1; work=$2; patches=$3
fi
[ -d "$pristine" ] || die "no pristine POV-Ray tree at $pristine"
[ -f "$patches/series" ] || die "no series file in $patches"

mapfile -t series < <(sed -e 's/#.*//' -e 's/[[:space:]]*$//' "$patches/series" | grep -v '^$' || true)

stage=$(mktemp -d "${TMPDIR:-/tmp}/povray-stage.XXXXXX")
trap 'rm -rf "$stage"' EXIT

# The files a patch touches, from its "+++ b/path" lines (-p1).
touched_by() { sed -n 's|^+++ [^/]*/\([^[:space:]]*\).*|\1|p' "$1"; }

declare -A targets=()
for p in "${series[@]}"; do
  [ -f "$patches/$p" ] || die "series names $p, which is not in $patches"
  while IFS= read -r f; do
    [ -n "$f" ] || continue
    targets["$f"]=1
    if [ -f "$pristine/$f" ] && [ ! -e "$stage/$f" ]; then
      mkdir -p "$stage/$(dirname "$f")"
      cp -p "$pristine/$f" "$stage/$f"
    fi
  done < <(touched_by "$patches/$p")
done

for p in "${series[@]}"; do
  if ! out=$(patch -d "$stage" -p1 --forward --batch --no-backup-if-mismatch -r - <"$patches/$p" 2>&1); then
    echo "apply-povray-patches: $p does not apply:" >&2
    grep -E 'FAILED|can.t find|No file to patch|malformed|Reversed|ignored' <<<"$out" | sed 's/^/  /' >&2 || echo "$out" | sed 's/^/  /' >&2
    exit 1
  fi
done

if [ $check_only -eq 1 ]; then
  echo "apply-povray-patches: all ${#series[@]} patches of the series apply"
  exit 0
fi

[ -d "$work" ] || die "no work tree at $work"
manifest="$work/.hfnpr-patched-files"
declare -A previous=()
if [ -f "$manifest" ]; then
  while IFS= read -r f; do [ -n "$f" ] && previous["$f"]=1; done <"$manifest"
fi

changed=0
sync_file() {  # sync_file SOURCE DEST: copy when the content differs; SOURCE missing: remove DEST
  local src=$1 dst=$2
  if [ -e "$src" ]; then
    if ! cmp -s "$src" "$dst"; then
      mkdir -p "$(dirname "$dst")"
      cp "$src" "$dst"
      changed=$((changed + 1))
    fi
  elif [ -e "$dst" ]; then
    rm -f "$dst"
    changed=$((changed + 1))
  fi
}
for f in "${!targets[@]}"; do sync_file "$stage/$f" "$work/$f"; done
for f in "${!previous[@]}"; do
  [ -n "${targets[$f]:-}" ] || sync_file "$pristine/$f" "$work/$f"
done
printf '%s\n' "${!targets[@]}" | sort >"$manifest.tmp"
mv "$manifest.tmp" "$manifest"
echo "apply-povray-patches: ${#series[@]} patches applied, $changed files updated"
