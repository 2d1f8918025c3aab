#!/usr/bin/env bash
# The robot tests' own sounds (the others come from tests/speech/data). Needs Debian's espeak-ng and sox.
# Run from anywhere: bash tests/robot/data/make_fixtures.sh
set -euo pipefail
cd "$(dirname "$0")"
VOICE=en-us  # as tests/speech/data: the voice tiny.en hears best

say() {  # say FILE TEXT: espeak-ng at its 22.05 kHz, then 16 kHz mono 16-bit
  espeak-ng -v "$VOICE" -w "/tmp/$1.raw.wav" "$2"
  sox "/tmp/$1.raw.wav" -r 16000 -c 1 -b 16 "$1.wav"
  rm -f "/tmp/$1.raw.wav"
}

# Through the live microphone path tiny.en hears "Yes that is my name." as "Yes, that did my name."
# (the file path hears it right), which is no confirmation ("that is right" and "that is correct" fare
# no better: "that's it right", "that did correct"); "Yes, correct." is heard right, at about 0.7.
say yes-correct "Yes, correct."
