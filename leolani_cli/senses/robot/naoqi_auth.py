"""NAOqi 2.9's login (user and password), read from the environment or a config file, never the command line.

A password on the command line would be in the shell's history and in every ``ps`` listing.
Order: ``LEOLANI_NAOQI_USER`` and ``LEOLANI_NAOQI_PASSWORD``; else the ``[naoqi]`` table of the file
``LEOLANI_ROBOT_CONFIG`` names, or of ``robot.toml`` in the user config directory::

    [naoqi]
    user = "nao"
    password = "..."
"""

from __future__ import annotations

import os
import tomllib
from dataclasses import dataclass
from pathlib import Path

from leolani_cli.senses.robot.body import RobotError

USER_VARIABLE = "LEOLANI_NAOQI_USER"
PASSWORD_VARIABLE = "LEOLANI_NAOQI_PASSWORD"
CONFIG_VARIABLE = "LEOLANI_ROBOT_CONFIG"


@dataclass(frozen=True)
class Login:
    """A NAOqi user and password, and where they were read (for messages, never the password)."""

    user: str
    password: str
    origin: str

    def __repr__(self) -> str:  # the password never reaches a log or a traceback
        return f"Login(user={self.user!r}, origin={self.origin!r})"


def config_path() -> Path:
    """The robot config file: ``LEOLANI_ROBOT_CONFIG``, or ``robot.toml`` in the user config directory."""
    if os.environ.get(CONFIG_VARIABLE):
        return Path(os.environ[CONFIG_VARIABLE])
    from platformdirs import user_config_dir

    return Path(user_config_dir("leolani", appauthor=False)) / "robot.toml"


def read_login() -> Login | None:
    """The login from the environment or the config file; None when neither has one.

    Raises:
        RobotError: only half a login is given, or the config file is not TOML.
    """
    user, password = os.environ.get(USER_VARIABLE), os.environ.get(PASSWORD_VARIABLE)
    if user or password:
        if not (user and password):
            raise RobotError(f"set both {USER_VARIABLE} and {PASSWORD_VARIABLE}, or neither")
        return Login(user, password, "the environment")
    path = config_path()
    if not path.is_file():
        return None
    try:
        table = tomllib.loads(path.read_text(encoding="utf-8")).get("naoqi", {})
    except (OSError, UnicodeDecodeError, tomllib.TOMLDecodeError) as exc:
        raise RobotError(f"{path}: cannot read the robot config ({' '.join(str(exc).split())})") from None
    if not table:
        return None
    user, password = table.get("user"), table.get("password")
    if not (isinstance(user, str) and isinstance(password, str) and user and password):
        raise RobotError(f"{path}: [naoqi] needs both user and password as strings")
    return Login(user, password, str(path))


class _Authenticator:
    """What libqi asks a client for when the robot wants a login: ``initialAuthData``."""

    def __init__(self, login: Login) -> None:
        self._login = login

    def initialAuthData(self) -> dict[str, str]:  # noqa: N802 - libqi's name
        return {"user": self._login.user, "token": self._login.password}


class AuthenticatorFactory:
    """Given to ``qi.Session.setClientAuthenticatorFactory``: one authenticator per connection."""

    def __init__(self, login: Login) -> None:
        self._login = login

    def newAuthenticator(self) -> _Authenticator:  # noqa: N802 - libqi's name
        return _Authenticator(self._login)
