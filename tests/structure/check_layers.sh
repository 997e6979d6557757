#!/usr/bin/env bash
# The layers of src/ (docs/design.md): each folder may include only the folders below it, and the
# third-party headers only where the build links them. Fails, naming the file and the include,
# on an include that goes up or sideways.
# Usage: check_layers.sh SRC_DIR
set -uo pipefail
src=${1:?usage: check_layers.sh SRC_DIR}
cd "$src" || exit 2

# layer -> the layers its files may include (itself included)
declare -A allowed=(
  [core]="core"
  [rheology]="core rheology"
  [reference]="core reference"
  [world]="core rheology world"
  [io]="core rheology world io"
  [scenarios]="core rheology reference world io scenarios"
  [bench]="core rheology world io scenarios bench"
  [render]="core io render"
  [apps]="core rheology reference world io scenarios bench render apps"
)
# third-party header (a regular expression on the include) -> the folder prefixes that may use it
declare -A third_party=(
  ['^(bt[A-Za-z]*\.h|Bullet[A-Za-z]*/|LinearMath/)']="world/bullet/"
  ['^(GL/|osmesa)']="render/"
  ['^assimp/']="io/"
  ['^toml\+\+/']="scenarios/"
  ['^(ft2build\.h|freetype/|png\.h)']="render/"
  ['^omp\.h']="core/parallel.hpp world/"
)

fail=0
count=0
while IFS= read -r file; do
  layer=${file%%/*}
  if [ -z "${allowed[$layer]+x}" ]; then
    echo "check_layers: $file: folder '$layer' is not a known layer (add it to this script and to docs/design.md)"
    fail=1
    continue
  fi
  while IFS= read -r line; do
    count=$((count + 1))
    inc=$(sed -E 's/^[[:space:]]*#[[:space:]]*include[[:space:]]*[<"]([^>"]+)[>"].*/\1/' <<<"$line")
    if [[ $line =~ \" ]]; then
      target=${inc%%/*}
      [[ $inc == */* ]] || continue  # a sibling header or an .inc of the same folder
      if [[ " ${allowed[$layer]} " != *" $target "* ]]; then
        echo "check_layers: $file includes \"$inc\": $layer may include only ${allowed[$layer]}"
        fail=1
      fi
    else
      for re in "${!third_party[@]}"; do
        if [[ $inc =~ $re ]]; then
          ok=0
          for prefix in ${third_party[$re]}; do [[ $file == "$prefix"* ]] && ok=1; done
          if [ $ok -eq 0 ]; then
            echo "check_layers: $file includes <$inc>: only ${third_party[$re]} may"
            fail=1
          fi
        fi
      done
    fi
  done < <(grep -E '^[[:space:]]*#[[:space:]]*include' "$file")
done < <(find . -type f \( -name '*.hpp' -o -name '*.cpp' -o -name '*.inc' \) | sed 's#^\./##' | sort)

if [ $fail -ne 0 ]; then exit 1; fi
echo "check_layers: $count includes in $src follow the layers"
