"""``/why``: what the robot intends and why, and where its last answer came from, as plain data."""

from __future__ import annotations

from leolani_cli.dialogue.controller import Controller


def explain(controller: Controller) -> dict:
    """The active intention with its desire and reason, and the mentions behind the last answer."""
    active = controller.active
    plan = controller.speech.plan
    claims = []
    for answer in controller.beliefs.last_answer:
        claims.append({
            "claim": f"{answer.subject} {answer.predicate} {answer.object}",
            "mentions": [
                {
                    "source": m.source,
                    "kind": m.source_kind,
                    "time": m.time.isoformat(sep=" ") if m.time else None,
                    "polarity": m.perspective.polarity.value,
                    "certainty": m.perspective.certainty.value,
                    "sentiment": m.perspective.sentiment.value,
                    "emotion": m.perspective.emotion.value if m.perspective.emotion else None,
                    "utterance": m.utterance,
                }
                for m in answer.mentions
            ],
        })
    return {
        "intention": plan("intentions", active.intention.value),
        "desire": plan("desires", active.desire.value) if active.desire else None,
        "reason": active.reason,
        "claims": claims,
    }
