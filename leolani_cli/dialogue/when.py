"""Times as people say them: "just now", "two hours ago", "yesterday", "on Friday 8 November".

The words come from ``grammars/en/dialogue.toml`` (``[calendar]`` and the ``when_*`` templates);
the rule is which phrase fits how long ago a time was, counted from her clock.
"""

from __future__ import annotations

from datetime import datetime

from leolani_cli.language.grammar import load_grammar


def _calendar(key: str) -> list[str]:
    return load_grammar().dialogue_words["calendar"][key].split()


def number_word(n: int) -> str:
    """``two`` for 2 (up to the calendar's number words), else the digits."""
    words = _calendar("numbers")
    return words[n - 1] if 0 < n <= len(words) else str(n)


def clock_time(time: datetime) -> str:
    """``16:00``."""
    return f"{time.hour}:{time.minute:02d}"


def date_said(time: datetime, now: datetime | None = None) -> str:
    """``Friday 8 November`` (with the year when it is not this year's)."""
    text = f"{_calendar('days')[time.weekday()]} {time.day} {_calendar('months')[time.month - 1]}"
    return text if now is None or now.year == time.year else f"{text} {time.year}"


def when_said(speech, time: datetime, now: datetime) -> str:
    """How long ago ``time`` was, as a phrase that fits after a verb ("I met you yesterday")."""
    seconds = (now - time).total_seconds()
    days = (now.date() - time.date()).days
    if days <= 0:
        if seconds < 60:
            return speech.say("when_just_now")
        if seconds < 3600:
            return speech.say("when_minutes_ago", n=number_word(int(seconds // 60)),
                              unit=speech.count(int(seconds // 60), "minute").split(" ", 1)[1])
        hours = int(seconds // 3600)
        return speech.say("when_today", clock=clock_time(time), n=number_word(hours),
                          unit=speech.count(hours, "hour").split(" ", 1)[1])
    if days == 1:
        return speech.say("when_yesterday", clock=clock_time(time))
    if days < 7:
        return speech.say("when_days_ago", n=number_word(days), date=date_said(time, now))
    return speech.say("when_on", date=date_said(time, now))
