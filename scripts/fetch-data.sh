#!/usr/bin/env bash
# Fetches the real test volumes from Debian's packages without installing them:
#   data/engine.256x256x110  industrial CT, 8-bit headerless      (tachyon-doc)
#   data/brain.256x256x109   MRI head, 8-bit headerless           (tachyon-doc)
#   data/brainsmall.den      MRI head 128x128x84, VolPack .den    (libvolpack1-dev)
# `apt-get download` puts the .deb files into data/cache/, `dpkg-deb -x` unpacks them there.
# Idempotent: a volume already present with the right sha256 is left alone.
#   scripts/fetch-data.sh [DATA_DIR]     (default: data/ at the top of the tree)
set -euo pipefail

top="$(cd "$(dirname "$0")/.." && pwd)"
data_dir="${1:-$top/data}"
cache_dir="$data_dir/cache"

# name | package | file name inside the package (also tried with .gz) | sha256 of the volume
volumes=(
  "engine.256x256x110|tachyon-doc|engine.256x256x110|6af2fd00fc9af7d6fcc205f5b2f9945ecddccba91d8f882bbf4ff6a8eaf4a034"
  "brain.256x256x109|tachyon-doc|brain.256x256x109|92b0f7dd0cbadd2a5e84fc7a35060145d2a5d6f090bc7ae337a6f55365866bf9"
  "brainsmall.den|libvolpack1-dev|brainsmall.den|eebfa050a1775f556718c2c9716cb624bc2270392e82176b1ce4812b36d4f286"
)

say() { echo "fetch-data: $*"; }
die() { echo "fetch-data: error: $*" >&2; exit 1; }

for tool in apt-get dpkg-deb sha256sum gzip; do
  command -v "$tool" >/dev/null 2>&1 || die "'$tool' is not installed (needed to fetch the volumes)"
done

verified() {  # file sha256
  [ -f "$1" ] && [ "$(sha256sum "$1" | cut -d' ' -f1)" = "$2" ]
}

# Downloads and unpacks a package once per run; sets unpack_dir to where it is unpacked.
declare -A unpacked=()
unpack_dir=""
unpack() {  # package
  local pkg="$1" dir="$cache_dir/$1"
  if [ -z "${unpacked[$pkg]:-}" ]; then
    mkdir -p "$cache_dir"
    local deb
    deb="$(ls "$cache_dir"/"${pkg}"_*.deb 2>/dev/null | head -n1 || true)"
    if [ -z "$deb" ]; then
      say "downloading $pkg into $cache_dir"
      (cd "$cache_dir" && apt-get download "$pkg" >"$cache_dir/$pkg.log" 2>&1) ||
        die "apt-get download $pkg failed: $(tail -n1 "$cache_dir/$pkg.log") (full log: $cache_dir/$pkg.log; is the network up and 'apt-get update' done?)"
      deb="$(ls "$cache_dir"/"${pkg}"_*.deb 2>/dev/null | head -n1 || true)"
      [ -n "$deb" ] || die "apt-get download $pkg produced no .deb in $cache_dir"
    else
      say "using cached $(basename "$deb")"
    fi
    rm -rf "$dir"
    mkdir -p "$dir"
    dpkg-deb -x "$deb" "$dir" || die "dpkg-deb -x $deb failed (corrupt download? delete it and rerun)"
    unpacked[$pkg]=1
  fi
  unpack_dir="$dir"
}

mkdir -p "$data_dir"
fetched=0
for entry in "${volumes[@]}"; do
  IFS='|' read -r name pkg inner sum <<<"$entry"
  dest="$data_dir/$name"
  if verified "$dest" "$sum"; then
    say "$name present and verified"
    continue
  fi
  [ -e "$dest" ] && say "$name present but its sha256 is wrong: replacing it"
  unpack "$pkg"
  src="$(find "$unpack_dir" \( -name "$inner" -o -name "$inner.gz" \) \( -type f -o -type l \) | head -n1)"
  [ -n "$src" ] || die "$inner not found in package $pkg"
  tmp="$dest.tmp.$$"
  case "$src" in
    *.gz) gzip -dc "$src" >"$tmp" || { rm -f "$tmp"; die "cannot gunzip $src"; } ;;
    *)    cp -L "$src" "$tmp" ;;
  esac
  if ! verified "$tmp" "$sum"; then
    got="$(sha256sum "$tmp" | cut -d' ' -f1)"
    rm -f "$tmp"
    die "$name from $pkg has sha256 $got, expected $sum"
  fi
  mv -f "$tmp" "$dest"
  say "$name fetched from $pkg and verified ($(stat -c %s "$dest") bytes)"
  fetched=$((fetched + 1))
done
say "done: $fetched fetched, $(( ${#volumes[@]} - fetched )) already present, in $data_dir"
