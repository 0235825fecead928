#!/usr/bin/env bash
# Checks that README.md and docs/ describe the repository as it is.
#
# Usage: bash tests/docs/check_docs.sh [REPO_ROOT]   (default: two levels above this script)
#
# (a) Source paths. Every token in README.md and docs/*.md that looks like a path into the
#     source tree must name an existing file or directory. A token is a run of [A-Za-z0-9_./-]
#     (so a path inside backticks, brackets or a sentence is found; trailing dots and commas
#     are stripped). Two kinds are checked:
#     - a token starting with `src/`: it must exist relative to the repository root, as is;
#     - a short form, a token ending in .hpp, .cpp or .h that does not start with src/, such as
#       `boundary/wall_film.hpp`, `sisph/io/checkpoint.hpp`, `ppe/ppe_solver.cpp` or a bare
#       `angle.hpp`: some file under src/ must have a path ending in "/TOKEN" (the match starts
#       at a path component, so `wall_film.hpp` matches .../boundary/wall_film.hpp but `film.hpp`
#       does not). Short forms starting with tests/, apps/, scripts/ or postprocess/ must
#       exist relative to the root instead.
#     Each missing path is printed with the file and line that names it.
# (b) No development sessions. `grep -i session` over README.md and every text file under
#     docs/ must find nothing once identifiers containing "petsc" (any case, e.g. PetscSession,
#     petsc_session) are taken out of each line; this also catches "sessions", "session14" and
#     file names such as bench_session14.csv. Each offending line is printed.
# Exit status: 0 when both hold, 1 otherwise.
set -u
root=${1:-$(cd "$(dirname "$0")/../.." && pwd)}
cd "$root" || { echo "check_docs: no such directory: $root" >&2; exit 1; }

fail=0
docs=(README.md docs/*.md)
src_files=$(find src -type f 2>/dev/null)
flag=$(mktemp)

for f in "${docs[@]}"; do
  [ -f "$f" ] || continue
  # line:token for every path-like token
  grep -noE '[A-Za-z0-9_./-]+' "$f" | while IFS=: read -r line tok; do
    tok=${tok%%[.,]}; tok=${tok%%[.,]}
    case "$tok" in
      src/*)
        [ -e "$tok" ] || { echo "$f:$line: missing path: $tok"; echo x >&3; } ;;
      *.hpp|*.cpp|*.h)
        case "$tok" in
          tests/*|apps/*|scripts/*|postprocess/*)
            [ -e "$tok" ] || { echo "$f:$line: missing path: $tok"; echo x >&3; } ;;
          *)
            tok=${tok#./}
            if ! grep -qxF -e "src/$tok" <<<"$src_files" &&
               ! grep -qE -e "/$(sed 's/[.[\*^$]/\\&/g' <<<"$tok")\$" <<<"$src_files"; then
              echo "$f:$line: no file under src/ ends in: $tok"; echo x >&3
            fi ;;
        esac ;;
    esac
  done
done 3>>"$flag"
[ -s "$flag" ] && fail=1
rm -f "$flag"

# (b) sessions
while IFS= read -r hit; do
  text=${hit#*:*:}
  stripped=$(sed -E 's/[A-Za-z0-9_]*[Pp][Ee][Tt][Ss][Cc][A-Za-z0-9_]*//g' <<<"$text")
  if grep -qi session <<<"$stripped"; then
    echo "mentions a session: ${hit:0:200}"
    fail=1
  fi
done < <(grep -rniI session README.md docs 2>/dev/null; find docs -iname '*session*' | sed 's/$/:0: (file name)session/')

if [ "$fail" -ne 0 ]; then
  echo "check_docs: FAILED" >&2
  exit 1
fi
echo "check_docs: README.md and docs/ name only existing paths and no sessions"
