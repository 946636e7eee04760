#!/usr/bin/env bash
# The repository stands alone: a user's clone has nothing beside it.
#
# Usage: self_contained.sh SOURCE_DIR
#
# Fails, naming file and line, when a file tracked by git
#   1. names the team's working copy of the specification (the words listed in
#      `forbidden` below), which a clone does not have: cite docs/model.md,
#      docs/report.md or tests/golden/data/ instead;
#   2. is a Markdown file (*.md) with a relative link `[text](target)` that resolves
#      outside the repository, to a path no tracked file is at or under, or to an
#      `#anchor` that no heading of the target Markdown file gives.
# Skips (exit 77) only when SOURCE_DIR is not a git checkout (no .git); fails when git
# itself is missing or cannot list the files.
set -uo pipefail

src=${1:?usage: self_contained.sh SOURCE_DIR}
if [ ! -e "$src/.git" ]; then
  echo "self_contained: $src is not a git checkout (no .git); nothing to check, skipped"
  exit 77
fi
if ! command -v git >/dev/null 2>&1; then
  echo "self_contained: FAIL: $src is a git checkout but git is not installed; cannot list its files" >&2
  exit 1
fi
listing=$(mktemp) || exit 1
files=$(mktemp) || exit 1
trap 'rm -f "$listing" "$files"' EXIT
# -z: names as they are (no quoting of unusual characters); $files has one per line.
if ! git -C "$src" ls-files -z >"$listing"; then
  echo "self_contained: FAIL: 'git -C $src ls-files' failed (message above)" >&2
  exit 1
fi
tr '\0' '\n' <"$listing" >"$files"
if [ ! -s "$files" ]; then
  echo "self_contained: FAIL: git lists no tracked files in $src" >&2
  exit 1
fi

# Written so that this file does not match itself.
forbidden='shared/spe[c]|MODEL[.]md|report-layout[.]md|STYLE[.]md|DEVELOPERS[.]md|[.][.]/shared/'
problems=0

# 1. Citations of the working copy, in every tracked text file (binary files skipped).
cited=$(cd "$src" && xargs -0 grep -n -I -H -E "$forbidden" -- <"$listing" 2>/dev/null)
if [ -n "$cited" ]; then
  while IFS= read -r hit; do
    file=${hit%%:*}
    rest=${hit#*:}
    line=${rest%%:*}
    text=${rest#*:}
    word=$(printf '%s\n' "$text" | grep -o -E "$forbidden" | head -n 1)
    echo "$file:$line: cites '$word', which is not in the repository: $text"
    problems=$((problems + 1))
  done <<<"$cited"
fi

# 2. Relative links in Markdown files.
mapfile -d '' -t markdown < <(grep -z -E '\.md$' "$listing")
if ((${#markdown[@]})); then
  links=$(cd "$src" && LC_ALL=C awk '
    # GitHub-style anchor of a heading, compared with non-ASCII bytes removed on both
    # sides: lower case, only letters, digits, spaces, "-" and "_" kept, spaces to "-".
    function strip_ascii(s) { gsub(/[\200-\377]/, "", s); return s }
    function slug(text) {
      text = tolower(strip_ascii(text))
      gsub(/[^a-z0-9 _-]/, "", text)
      gsub(/ /, "-", text)
      return text
    }
    # Path `target` relative to the directory `dir` (both inside the repository),
    # normalised; "" when it climbs above the repository root.
    function resolve(dir, target,   path, n, parts, out, depth, i) {
      path = substr(target, 1, 1) == "/" ? substr(target, 2) : (dir == "" ? target : dir "/" target)
      n = split(path, parts, "/")
      depth = 0
      for (i = 1; i <= n; i++) {
        if (parts[i] == "" || parts[i] == ".") continue
        if (parts[i] == "..") {
          if (depth == 0) return ""
          depth--
          continue
        }
        out[++depth] = parts[i]
      }
      path = ""
      for (i = 1; i <= depth; i++) path = path (i > 1 ? "/" : "") out[i]
      return path == "" ? "." : path
    }
    FNR == 1 { fenced = 0; dir = FILENAME; if (!sub(/\/[^\/]*$/, "", dir)) dir = ""; seen_file[FILENAME] = 1 }
    /^[ \t]*(```|~~~)/ { fenced = !fenced; next }
    fenced { next }
    /^#+[ \t]/ {
      heading = $0
      sub(/^#+[ \t]+/, "", heading)
      sub(/[ \t]+#+[ \t]*$/, "", heading)
      s = slug(heading)
      count = used[FILENAME, s]++
      anchors[FILENAME, count ? s "-" count : s] = 1
    }
    {
      line = $0
      gsub(/`[^`]*`/, "", line)  # code spans hold no links
      while ((at = index(line, "](")) > 0) {
        line = substr(line, at + 2)
        if (substr(line, 1, 1) == "<") {
          end = index(line, ">")
          target = end ? substr(line, 2, end - 2) : ""
        } else {
          target = line
          sub(/[ \t)].*$/, "", target)
        }
        if (target == "" || target ~ /^[A-Za-z][A-Za-z0-9+.-]*:/) continue  # URL, mailto:
        nlinks++
        link_file[nlinks] = FILENAME
        link_line[nlinks] = FNR
        link_target[nlinks] = target
        link_dir[nlinks] = dir
      }
    }
    END {
      while ((getline tracked < TRACKED) > 0) {
        exists[tracked] = 1
        while (sub(/\/[^\/]*$/, "", tracked)) exists[tracked] = 1
      }
      exists["."] = 1
      for (i = 1; i <= nlinks; i++) {
        target = link_target[i]
        fragment = ""
        if ((hash = index(target, "#")) > 0) {
          fragment = substr(target, hash + 1)
          target = substr(target, 1, hash - 1)
        }
        sub(/\?.*$/, "", target)
        if (target == "") {
          path = link_file[i]
        } else {
          path = resolve(link_dir[i], target)
          if (path == "") {
            print link_file[i] ":" link_line[i] ": link (" link_target[i] ") leads outside the repository"
            continue
          }
          if (!(path in exists)) {
            print link_file[i] ":" link_line[i] ": link (" link_target[i] ") leads to " path ", which is not in the repository"
            continue
          }
        }
        if (fragment != "" && path ~ /\.md$/ && (path in seen_file) &&
            !((path, tolower(strip_ascii(fragment))) in anchors))
          print link_file[i] ":" link_line[i] ": link (" link_target[i] ") names no heading of " path
      }
    }' TRACKED="$files" "${markdown[@]}")
  if [ -n "$links" ]; then
    printf '%s\n' "$links"
    problems=$((problems + $(printf '%s\n' "$links" | wc -l)))
  fi
fi

if ((problems)); then
  echo "self_contained: FAIL: $problems problem(s) above; the repository must stand alone" >&2
  exit 1
fi
echo "self_contained: OK: $(wc -l <"$files") tracked files, ${#markdown[@]} Markdown files, no citation outside the repository, every relative link resolves"
