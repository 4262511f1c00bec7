#!/usr/bin/env bash
# make-test-ca.sh OUTDIR: a throw-away DDS Security set-up for mpcg (tests,
# local runs): an identity CA, a permissions CA, a key and certificate per
# process, the signed governance and one signed permissions file per process,
# laid out as `--secure OUTDIR` reads it (docs/security.md).
#
#   scripts/make-test-ca.sh OUTDIR          # writes OUTDIR (must not exist or be empty)
#   scripts/make-test-ca.sh --subject-hash CERT.pem
#                                           # SHA-256 (hex) of the DER subject name
#
# OUTDIR/
#   identity_ca.pem, permissions_ca.pem      the two CA certificates
#   governance.xml, governance.p7s           config/security/governance.xml, signed
#   <name>.<vendor>.cert, <name>.<vendor>.key  per identity and vendor (cyclone, fastdds)
#   permissions-<name>.xml, permissions-<name>.p7s
#                                            one per line of grants.txt, with its
#                                            partitions (vehicle-asv-1, vehicle-asv-2:
#                                            their vehicle's partition only)
#   private/                                 the CA keys (test only; keep real ones offline)
#   intruder.<vendor>.cert/.key, permissions-intruder.p7s
#                                            signed by the real CAs, but the grant
#                                            allows nothing (default DENY)
#   forged/    the intruder's real identity with permissions granting everything,
#              signed by a rogue permissions CA that it trusts itself
#   foreign/   an identity and permissions from a rogue CA altogether
#
# Why two certificates per process: Cyclone DDS 0.10.2 cannot parse the
# classic-DH handshake request that Fast DDS 2.9.1 sends when Fast DDS starts
# the handshake (docs/interop.md). The side whose identity has the
# smaller SHA-256 of its DER subject name starts. Every *.cyclone.cert here
# has a hash whose top bit is 0 and every *.fastdds.cert one whose top bit is
# 1 (a nonce in the OU is redrawn until it is so), so Cyclone always starts
# and every vendor mix handshakes. `--secure` picks <name>.<vendor>.cert
# when it exists, else <name>.cert.
#
# Keys: EC P-256 (MPCG_CA_KEY=rsa for RSA-2048). Certificates and
# permissions valid for 10 years from now - 1 day. Needs openssl.
set -euo pipefail

here="$(cd "$(dirname "${BASH_SOURCE[0]}")" && pwd)"
templates="${MPCG_SECURITY_TEMPLATES:-$here/../config/security}"
vendors=(cyclone fastdds)

# der_element_hash DER N: hex SHA-256 of the Nth (1-based) depth-2 element
# of a DER structure (a certificate's or a request's inner SEQUENCE).
der_element_hash() {
  local der="$1" n="$2" offset hl len
  read -r offset hl len < <(openssl asn1parse -inform DER -in "$der" |
    awk -v n="$n" '/d=2/ { i++; if (i == n) { split($1, o, ":"); h = $2; sub("hl=", "", h);
                 l = $3; if (l == "l=") l = $4; sub("l=", "", l); print o[1], h, l; exit } }')
  dd if="$der" bs=1 skip="$offset" count=$((hl + len)) status=none | sha256sum | cut -d' ' -f1
}

subject_hash() {  # CERT.pem -> hex SHA-256 of the DER-encoded subject Name
  local der n=5 hash
  der="$(mktemp)"
  openssl x509 -in "$1" -outform DER -out "$der"
  # tbsCertificate: [version,] serial, signature algorithm, issuer, validity,
  # subject; the version is there in v3 certificates only.
  openssl asn1parse -inform DER -in "$der" | awk '/d=2/ { print; exit }' | grep -q 'cont \[ 0 \]' &&
    n=6
  hash="$(der_element_hash "$der" "$n")"
  rm -f "$der"
  echo "$hash"
}

if [[ "${1:-}" == "--subject-hash" ]]; then
  subject_hash "$2"
  exit 0
fi
if [[ $# -ne 1 ]]; then
  echo "usage: $0 OUTDIR | --subject-hash CERT.pem" >&2
  exit 2
fi
command -v openssl >/dev/null || { echo "make-test-ca.sh: openssl not found" >&2; exit 1; }
out="$1"
if [[ -e "$out" && -n "$(ls -A "$out")" ]]; then
  echo "make-test-ca.sh: $out exists and is not empty" >&2
  exit 1
fi
mkdir -p "$out/private" "$out/forged" "$out/foreign"
chmod 700 "$out/private"

new_key() {  # FILE
  if [[ "${MPCG_CA_KEY:-ec}" == rsa ]]; then
    openssl genpkey -algorithm RSA -pkeyopt rsa_keygen_bits:2048 -out "$1" 2>/dev/null
  else
    openssl genpkey -algorithm EC -pkeyopt ec_paramgen_curve:P-256 -out "$1" 2>/dev/null
  fi
  chmod 600 "$1"
}

new_ca() {  # KEY CERT "CN"
  new_key "$1"
  openssl req -x509 -new -key "$1" -out "$2" -days 3650 -sha256 -subj "/C=HR/O=mpcg/CN=$3" \
    -addext "basicConstraints=critical,CA:TRUE" -addext "keyUsage=critical,keyCertSign,cRLSign,digitalSignature"
}

# The DER encoding of /C=HR/O=mpcg/OU=$1/CN=$2 as openssl req writes it
# (countryName a PrintableString, the rest UTF8String), in hex, in pure bash:
# drawing nonces needs no openssl process. The first certificate issued is
# checked against openssl's own encoding.
der_tlv() {  # TAG HEX -> REPLY: tag, length (short or 1-byte long form), value
  local len=$((${#2} / 2))
  if ((len < 128)); then printf -v REPLY '%s%02x%s' "$1" "$len" "$2"; else printf -v REPLY '%s81%02x%s' "$1" "$len" "$2"; fi
}
der_rdn() {  # OID-HEX TAG VALUE -> REPLY: SET { SEQUENCE { OID, string } }
  local text="$3" hex="" i value
  for ((i = 0; i < ${#text}; i++)); do printf -v hex '%s%02x' "$hex" "'${text:i:1}"; done
  der_tlv "$2" "$hex"; value="$REPLY"
  der_tlv 06 "$1"; der_tlv 30 "$REPLY$value"; der_tlv 31 "$REPLY"
}
name_hash() {  # OU CN -> stdout: hex SHA-256 of the DER Name
  local all="" esc="" i
  der_rdn 550406 13 HR; all+="$REPLY"
  der_rdn 55040a 0c mpcg; all+="$REPLY"
  der_rdn 55040b 0c "$1"; all+="$REPLY"
  der_rdn 550403 0c "$2"; all+="$REPLY"
  der_tlv 30 "$all"
  for ((i = 0; i < ${#REPLY}; i += 2)); do esc+="\\x${REPLY:i:2}"; done
  # shellcheck disable=SC2059
  printf "$esc" | sha256sum | cut -d' ' -f1
}

encoding_checked=""
# issue CA_KEY CA_CERT NAME VENDOR OUTPREFIX: a key and certificate whose
# subject hash has the vendor's top bit (0 for cyclone, 1 for fastdds).
issue() {
  local ca_key="$1" ca_cert="$2" name="$3" vendor="$4" prefix="$5" nonce hash want
  [[ "$vendor" == cyclone ]] && want='[0-7]' || want='[89a-f]'
  for nonce in $(seq 1 64); do
    hash="$(name_hash "$vendor-$nonce" "$name")"
    # shellcheck disable=SC2053
    [[ "${hash:0:1}" == $want ]] && break
  done
  # shellcheck disable=SC2053
  [[ "${hash:0:1}" == $want ]] || { echo "make-test-ca.sh: no $vendor nonce for $name" >&2; return 1; }
  new_key "$prefix.key"
  openssl req -new -key "$prefix.key" -subj "/C=HR/O=mpcg/OU=$vendor-$nonce/CN=$name" |
    openssl x509 -req -CA "$ca_cert" -CAkey "$ca_key" -set_serial "0x$(openssl rand -hex 8)" \
      -days 3650 -sha256 -out "$prefix.cert" \
      -extfile <(printf 'basicConstraints=critical,CA:FALSE\nkeyUsage=critical,digitalSignature\n') \
      2>/dev/null
  if [[ -z "$encoding_checked" ]]; then
    [[ "$(subject_hash "$prefix.cert")" == "$hash" ]] ||
      { echo "make-test-ca.sh: subject encoding differs from openssl's ($prefix.cert)" >&2; return 1; }
    encoding_checked=yes
  fi
}

subject_of() {  # CERT -> RFC 2253 subject, as the permissions file needs it
  openssl x509 -in "$1" -noout -subject -nameopt RFC2253 | sed 's/^subject=//'
}

partitions_xml() {  # "a,b" -> <partition>a</partition><partition>b</partition>
  local list="$1" partition
  IFS=',' read -ra partitions <<<"$list"
  for partition in "${partitions[@]}"; do printf '<partition>%s</partition>' "$partition"; done
}

topics_xml() {  # "a,b,c" -> <topic>a</topic>...
  local list="$1" topic
  [[ "$list" == "-" || -z "$list" ]] && return 0
  IFS=',' read -ra topics <<<"$list"
  for topic in "${topics[@]}"; do printf '<topic>%s</topic>' "$topic"; done
}

not_before="$(date -u -d '-1 day' +%Y-%m-%dT%H:%M:%S)"
not_after="$(date -u -d '+10 years' +%Y-%m-%dT%H:%M:%S)"

# criteria ELEMENT TOPICS PARTITIONS -> <publish>/<subscribe> elements: one
# without <partitions> (the default partition only) unless PARTITIONS is
# set, then one with them; a "-" among them keeps the default one too.
criteria() {
  local element="$1" topics="$2" partitions="$3" named=""
  [[ "$topics" == "-" ]] && return 0
  if [[ -z "$partitions" || ",$partitions," == *,-,* ]]; then
    printf '<%s><topics>%s</topics></%s>' "$element" "$(topics_xml "$topics")" "$element"
  fi
  named="$(echo "$partitions" | tr ',' '\n' | { grep -v '^-$' || true; } | paste -sd, -)"
  [[ -z "$named" ]] && return 0
  # The XSD's order: topics, then partitions.
  printf '<%s><topics>%s</topics><partitions>%s</partitions></%s>' "$element" \
    "$(topics_xml "$topics")" "$(partitions_xml "$named")" "$element"
}

# permissions NAME PUBLISH SUBSCRIBE PARTITIONS CERT... > XML: one grant per
# certificate.
permissions() {
  local name="$1" publish="$2" subscribe="$3" partitions="$4" cert rule
  shift 4
  rule="<domains><id_range><min>0</min><max>230</max></id_range></domains>"
  rule+="$(criteria publish "$publish" "$partitions")"
  rule+="$(criteria subscribe "$subscribe" "$partitions")"
  echo '<?xml version="1.0" encoding="UTF-8"?>'
  echo '<dds xmlns:xsi="http://www.w3.org/2001/XMLSchema-instance"' \
    'xsi:noNamespaceSchemaLocation="http://www.omg.org/spec/DDS-SECURITY/20170901/omg_shared_ca_permissions.xsd">'
  echo '  <permissions>'
  for cert in "$@"; do
    echo "    <grant name=\"$(basename "$cert" .cert)\">"
    echo "      <subject_name>$(subject_of "$cert")</subject_name>"
    echo "      <validity><not_before>$not_before</not_before><not_after>$not_after</not_after></validity>"
    if [[ "$publish" == "-" && "$subscribe" == "-" ]]; then
      # Nothing granted: deny every mpcg topic, and nothing else is allowed.
      echo "      <deny_rule>$rule<publish><topics><topic>*</topic></topics></publish><subscribe><topics><topic>*</topic></topics></subscribe></deny_rule>"
    else
      echo "      <allow_rule>$rule</allow_rule>"
    fi
    echo '      <default>DENY</default>'
    echo '    </grant>'
  done
  echo '  </permissions>'
  echo '</dds>'
}

sign() {  # CA_KEY CA_CERT IN OUT: the S/MIME signature both vendors read
  openssl smime -sign -in "$3" -text -out "$4" -signer "$2" -inkey "$1"
}

# --- the real CAs and the governance
new_ca "$out/private/identity_ca.key" "$out/identity_ca.pem" "mpcg identity CA"
new_ca "$out/private/permissions_ca.key" "$out/permissions_ca.pem" "mpcg permissions CA"
cp "$templates/governance.xml" "$out/governance.xml"
sign "$out/private/permissions_ca.key" "$out/permissions_ca.pem" "$out/governance.xml" \
  "$out/governance.p7s"

# --- one identity per line of grants.txt, and the intruder
while read -r name publish subscribe partitions; do
  [[ -z "$name" || "$name" == \#* ]] && continue
  publish="${publish#publish=}"
  subscribe="${subscribe#subscribe=}"
  partitions="${partitions#partitions=}"
  certs=()
  for vendor in "${vendors[@]}"; do
    issue "$out/private/identity_ca.key" "$out/identity_ca.pem" "$name" "$vendor" \
      "$out/$name.$vendor"
    certs+=("$out/$name.$vendor.cert")
  done
  permissions "$name" "$publish" "$subscribe" "$partitions" "${certs[@]}" >"$out/permissions-$name.xml"
  sign "$out/private/permissions_ca.key" "$out/permissions_ca.pem" \
    "$out/permissions-$name.xml" "$out/permissions-$name.p7s"
done < <(cat "$templates/grants.txt"; echo "intruder publish=- subscribe=-")

# --- forged/: the intruder's real identity, everything granted by a rogue
# permissions CA (the one it trusts locally; our processes do not).
rogue_key="$out/private/rogue_ca.key"
rogue="$out/private/rogue_ca.pem"
new_ca "$rogue_key" "$rogue" "rogue CA"
cp "$out/identity_ca.pem" "$out/forged/identity_ca.pem"
all="mpcg/*"
for dir in forged foreign; do
  cp "$out/governance.xml" "$out/$dir/governance.xml"
  cp "$rogue" "$out/$dir/permissions_ca.pem"
  sign "$rogue_key" "$rogue" "$out/$dir/governance.xml" "$out/$dir/governance.p7s"
done
certs=()
for vendor in "${vendors[@]}"; do
  cp "$out/intruder.$vendor.cert" "$out/intruder.$vendor.key" "$out/forged/"
  certs+=("$out/forged/intruder.$vendor.cert")
done
permissions intruder "$all" "$all" "-,*" "${certs[@]}" >"$out/forged/permissions-intruder.xml"
sign "$rogue_key" "$rogue" "$out/forged/permissions-intruder.xml" "$out/forged/permissions-intruder.p7s"

# --- foreign/: identity and permissions both from the rogue CA.
cp "$rogue" "$out/foreign/identity_ca.pem"
certs=()
for vendor in "${vendors[@]}"; do
  issue "$rogue_key" "$rogue" intruder "$vendor" "$out/foreign/intruder.$vendor"
  certs+=("$out/foreign/intruder.$vendor.cert")
done
permissions intruder "$all" "$all" "-,*" "${certs[@]}" >"$out/foreign/permissions-intruder.xml"
sign "$rogue_key" "$rogue" "$out/foreign/permissions-intruder.xml" "$out/foreign/permissions-intruder.p7s"

