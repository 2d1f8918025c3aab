#!/usr/bin/env bash
# Regenerates the WAV fixtures of tests/speech (see README.md). Needs Debian's espeak-ng and sox.
# Run from anywhere: bash tests/speech/data/make_fixtures.sh
set -euo pipefail
cd "$(dirname "$0")"
VOICE=en-us  # the voice whose "Selene" tiny.en spells right (en and en-gb-x-rp give "Salina", "Celine")

say() {  # say FILE TEXT: espeak-ng at its 22.05 kHz, then 16 kHz mono 16-bit
  espeak-ng -v "$VOICE" -w "/tmp/$1.raw.wav" "$2"
  sox "/tmp/$1.raw.wav" -r 16000 -c 1 -b 16 "$1.wav"
  rm -f "/tmp/$1.raw.wav"
}

say my-name-is-selene "My name is Selene."
say yes-that-is-my-name "Yes that is my name."
say i-am-from-mexico "I am from Mexico."
# Other rates and layouts: 8 kHz mono (a telephone), and espeak-ng's own 22.05 kHz in stereo.
sox i-am-from-mexico.wav -r 8000 i-am-from-mexico-8k.wav
espeak-ng -v "$VOICE" -w /tmp/stereo.raw.wav "I am from Mexico."
sox /tmp/stereo.raw.wav -c 2 i-am-from-mexico-22k-stereo.wav remix 1 1
rm -f /tmp/stereo.raw.wav
# Bad input: a second of digital silence, and speech amplified twentyfold (clipped).
sox -n -r 16000 -c 1 -b 16 silence.wav trim 0 1.0
sox i-am-from-mexico.wav clipped.wav vol 20 2>/dev/null
