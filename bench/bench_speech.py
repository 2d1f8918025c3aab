"""Speech recognition: real-time factor of each recogniser, and word error rate on the golden transcripts.

The person lines of transcripts/*.txt are synthesised with espeak-ng in two voices (into a
temporary directory, never committed), cut by WebRTC VAD as `leolani listen` does, and
recognised. The word error rate counts names (the people of the transcripts, the hardest words
for a recogniser) apart from the other words. The real-time factor is recognition time over audio
time, the median of several runs over all the utterances; beside it the CPU time per audio second
(all threads of this process), which a busy machine disturbs less, and the load average.

    python bench/bench_speech.py [--asr whisper vosk:ko] [--voices en-us en-gb-x-rp] [--runs 3] [--limit 40]
                                 [--hints none names]

``--hints names``: the recogniser is told the names of the transcripts' people, as the chat tells
it the names of the friends in her brain (`expect`); ``none``: it is told nothing. Strangers who
say "My name is NAME." with names that are not hints show what hints cost.

Needs the speech extra and Debian's espeak-ng. Vosk has no English model on PyPI: with
``vosk:ko`` (the Korean model) only its real-time factor means something.
"""

from __future__ import annotations

import argparse
import os
import re
import statistics
import subprocess
import sys
import tempfile
import time
from pathlib import Path

ROOT = Path(__file__).resolve().parents[1]
sys.path.insert(0, str(ROOT))

PERSON_LINE = re.compile(r"^(?P<name>[A-Z][\w ]*?)\s*(\((?P<conf>[0-9.]+)\))?:\s*(?P<text>.+)$")
NUMBERS = {w: str(i) for i, w in enumerate("zero one two three four five six seven eight nine ten".split())}


def _contractions() -> dict[str, str]:
    """The grammar's contractions ("i'm" = "i am"): she reads both alike, so both count as one."""
    import tomllib

    with (ROOT / "grammars" / "en" / "lexicon.toml").open("rb") as f:
        return tomllib.load(f)["contractions"]


CONTRACTIONS = _contractions()


def person_lines(limit: int) -> tuple[list[str], set[str]]:
    """The distinct person lines of the golden transcripts (up to ``limit``), and the people's names."""
    lines: list[str] = []
    names: set[str] = {"leolani"}  # the robot is named too ("Hello Leolani.")
    for path in sorted((ROOT / "transcripts").glob("*.txt")):
        for raw in path.read_text(encoding="utf-8").splitlines():
            for m in re.finditer(r"\[(\w+) (?:arrives|leaves)\]|@(?:friend|told) (\w+)", raw):
                names.add((m.group(1) or m.group(2)).casefold())
            m = PERSON_LINE.match(raw.strip())
            if m and not raw.startswith(("L:", "L~")) and m.group("name") != "L":
                names.add(m.group("name").casefold())
                text = m.group("text").strip()
                if text not in lines and normalise(text):
                    lines.append(text)
    return lines[:limit], names


# Strangers introducing themselves: names of no one in the transcripts, so never among the hints.
# What hints cost is here: a stranger's name heard as the name of someone she knows.
STRANGERS = ["Wiebke", "Maartje", "Joost", "Sanne", "Daan", "Femke", "Oliver", "Grace"]


def introductions(voices: list[str], directory: Path) -> list[tuple[str, str, Path]]:
    """ "My name is NAME." for each stranger, in each voice."""
    made = []
    for voice in voices:
        for name in STRANGERS:
            path = directory / f"stranger-{voice}-{name}.wav"
            subprocess.run(["espeak-ng", "-v", voice, "-w", str(path), f"My name is {name}."], check=True,
                           capture_output=True)
            made.append((voice, name, path))
    return made


def normalise(text: str) -> list[str]:
    """Words as compared: case, punctuation, number spelling and contractions folded (on both sides)."""
    words = re.sub(r"[^\w' ]+", " ", text.casefold().replace("-", " ")).split()
    return [NUMBERS.get(w, w) for word in words for w in CONTRACTIONS.get(word, word).split()]


def align(ref: list[str], hyp: list[str]) -> list[tuple[str | None, str | None]]:
    """A minimum edit alignment of two word lists: pairs (ref word or None, hyp word or None)."""
    n, m = len(ref), len(hyp)
    cost = [[0] * (m + 1) for _ in range(n + 1)]
    for i in range(n + 1):
        cost[i][0] = i
    for j in range(m + 1):
        cost[0][j] = j
    for i in range(1, n + 1):
        for j in range(1, m + 1):
            cost[i][j] = min(cost[i - 1][j] + 1, cost[i][j - 1] + 1, cost[i - 1][j - 1] + (ref[i - 1] != hyp[j - 1]))
    pairs: list[tuple[str | None, str | None]] = []
    i, j = n, m
    while i or j:
        if i and j and cost[i][j] == cost[i - 1][j - 1] + (ref[i - 1] != hyp[j - 1]):
            pairs.append((ref[i - 1], hyp[j - 1]))
            i, j = i - 1, j - 1
        elif i and cost[i][j] == cost[i - 1][j] + 1:
            pairs.append((ref[i - 1], None))
            i -= 1
        else:
            pairs.append((None, hyp[j - 1]))
            j -= 1
    return pairs[::-1]


def errors(ref: list[str], hyp: list[str], names: set[str]) -> dict[str, int]:
    """Errors of a hypothesis, split between names and other words (insertions count as other words)."""
    counts = {"words": 0, "word_errors": 0, "names": 0, "name_errors": 0}
    for r, h in align(ref, hyp):
        kind = "name" if r in names else "word"
        if r is not None:
            counts[f"{kind}s"] += 1
        if r != h:
            counts[f"{kind}_errors"] += 1
    return counts


def synthesise(lines: list[str], voices: list[str], directory: Path) -> list[tuple[str, str, Path]]:
    """One WAV per line and voice, made by espeak-ng."""
    made = []
    for voice in voices:
        for index, text in enumerate(lines):
            path = directory / f"{voice}-{index:03d}.wav"
            subprocess.run(["espeak-ng", "-v", voice, "-w", str(path), text], check=True, capture_output=True)
            made.append((voice, text, path))
    return made


def bench(spec: str, utterances, names: set[str], runs: int, hints: str = "none", strangers=()) -> dict:
    from leolani_cli.senses.hearing.audio import read_wav
    from leolani_cli.senses.hearing.listening import speech_of
    from leolani_cli.senses.hearing.recognition import expect, open_recogniser

    started = time.perf_counter()
    recogniser = open_recogniser(spec)
    load = time.perf_counter() - started
    # As in the chat: the people she knows, not her own name (alone in the prompt, it pulls a
    # stranger's name to it: "My name is Selene" heard as "My name is Leolani").
    hinted = hints == "names" and expect(recogniser, sorted(n.title() for n in names - {"leolani"}))
    prepared = []
    for voice, text, path in utterances:
        speech, _ = speech_of(read_wav(path))
        prepared.append((voice, text, speech))
    rtfs, cpus, per_voice, misheard = [], [], {}, []
    loads = [os.getloadavg()[0]]
    for run in range(runs):
        spent = cpu = audio = 0.0
        for voice, text, speech in prepared:
            t0, c0 = time.perf_counter(), time.process_time()
            heard = recogniser.transcribe(speech)
            spent += time.perf_counter() - t0
            cpu += time.process_time() - c0
            audio += speech.seconds
            if run == 0:
                counts = errors(normalise(text), normalise(heard.text), names)
                total = per_voice.setdefault(voice, {"words": 0, "word_errors": 0, "names": 0, "name_errors": 0})
                for key, value in counts.items():
                    total[key] += value
                if counts["word_errors"] or counts["name_errors"]:
                    misheard.append((voice, text, heard.text))
        rtfs.append(spent / audio)
        cpus.append(cpu / audio)
        loads.append(os.getloadavg()[0])
    met = {"right": 0, "as someone known": 0, "other": 0}
    for voice, name, path in strangers:
        heard = normalise(recogniser.transcribe(speech_of(read_wav(path))[0]).text)
        kind = "right" if name.casefold() in heard else "as someone known" if names & set(heard) else "other"
        met[kind] += 1
    return {"strangers": met,"recogniser": recogniser.name + (" + names" if hinted else ""), "load_seconds": load, "rtf_runs": rtfs,
            "cpu_runs": cpus, "loads": loads, "voices": per_voice,
            "misheard": misheard, "utterances": len(prepared), "audio_seconds": audio}


def rate(errors_: int, total: int) -> str:
    return f"{errors_ / total:.1%} ({errors_}/{total})" if total else "-"


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--asr", nargs="+", default=["whisper", "vosk:ko"])
    parser.add_argument("--voices", nargs="+", default=["en-us", "en-gb-x-rp"])
    parser.add_argument("--runs", type=int, default=3)
    parser.add_argument("--limit", type=int, default=40, help="person lines at most (each in every voice)")
    parser.add_argument("--hints", nargs="+", choices=["none", "names"], default=["none", "names"],
                        help="run without hints, and/or with the people's names as hints")
    parser.add_argument("--show-errors", action="store_true", help="list the utterances misheard")
    args = parser.parse_args()
    lines, names = person_lines(args.limit)
    with tempfile.TemporaryDirectory(prefix="bench-speech-") as tmp:
        utterances = synthesise(lines, args.voices, Path(tmp))
        strangers = introductions(args.voices, Path(tmp))
        print(f"{len(lines)} person lines x {len(args.voices)} voices = {len(utterances)} utterances; "
              f"names: {', '.join(sorted(names))}")
        print("| recogniser | voice | WER, words other than names | names misheard | all words |")
        print("|---|---|---|---|---|")
        results = [bench(spec, utterances, names, args.runs, hints, strangers) for spec in args.asr for hints in args.hints
                   if hints == "none" or not spec.startswith("vosk")]
        for result in results:
            for voice, c in result["voices"].items():
                print(f"| {result['recogniser']} | {voice} | {rate(c['word_errors'], c['words'])} | "
                      f"{rate(c['name_errors'], c['names'])} | "
                      f"{rate(c['word_errors'] + c['name_errors'], c['words'] + c['names'])} |")
        print()
        print("| recogniser | real-time factor, median of runs | runs | CPU s per audio s, median | "
              "load average (1 min) | model load |")
        print("|---|---|---|---|---|---|")
        for result in results:
            runs = ", ".join(f"{r:.3f}" for r in result["rtf_runs"])
            loads = result["loads"]
            print(f"| {result['recogniser']} | {statistics.median(result['rtf_runs']):.3f} | {runs} | "
                  f"{statistics.median(result['cpu_runs']):.3f} | {min(loads):.1f}-{max(loads):.1f} | "
                  f"{result['load_seconds']:.1f} s |")
        print()
        print(f"| recogniser | {len(strangers)} strangers saying \"My name is NAME.\": name heard right | "
              "heard as someone known | other |")
        print("|---|---|---|---|")
        for result in results:
            met = result["strangers"]
            print(f"| {result['recogniser']} | {met['right']} | {met['as someone known']} | {met['other']} |")
        if args.show_errors:
            for result in results:
                for voice, text, heard in result["misheard"]:
                    print(f"{result['recogniser']} {voice}: {text!r} -> {heard!r}")


if __name__ == "__main__":
    main()
