"""Errors as answers: one JSON message (``{"detail": ...}``) with a 4xx status for what the
request got wrong, never a traceback.

A GaitScope error is the library's message; a malformed request is pydantic's, summarised; an
operating-system error that reaches the app (a safety net: routes check names and lengths
first) is the file's name and the reason. Messages quote what the request sent, so runs of
text longer than :data:`MAX_WORD` characters (far longer than any path) are shortened: a
request may send megabytes.
"""

from __future__ import annotations

import errno
import re
from pathlib import Path

from fastapi import FastAPI, Request
from fastapi.exceptions import RequestValidationError
from fastapi.responses import JSONResponse

from gaitscope.exceptions import GaitScopeError
from gaitscope.server._loading import LoadError
from gaitscope.server._paths import PathNotAllowedError
from gaitscope.server._sessions import NotFoundError
from gaitscope.server._study_run import StudyRunningError
from gaitscope.server._uploads import UploadTooLargeError
from gaitscope.server.schemas import ErrorOut, FieldProblemOut

#: Longest run of non-blank characters quoted whole in a message.
MAX_WORD = 300
#: Validation problems listed in one message (the rest are counted).
MAX_PROBLEMS = 5

#: HTTP status of an operating-system error: the request's fault (4xx) or the machine's.
OS_ERROR_STATUS = {
    errno.ENAMETOOLONG: 400,
    errno.ELOOP: 400,
    errno.EINVAL: 400,
    errno.EISDIR: 400,
    errno.ENOENT: 404,
    errno.ENOTDIR: 404,
    errno.EACCES: 403,
    errno.EPERM: 403,
    errno.EROFS: 403,
    errno.ENOSPC: 507,
    errno.EDQUOT: 507,
}


def shorten(message: str) -> str:
    """``message`` with every run of more than :data:`MAX_WORD` non-blank characters cut to
    its start, its length and its end."""

    def cut(match: re.Match[str]) -> str:
        word = match.group(0)
        return f"{word[:60]}…[{len(word)} characters]…{word[-20:]}"

    return re.sub(rf"\S{{{MAX_WORD + 1},}}", cut, message)


def status_for(exc: GaitScopeError) -> int:
    """The HTTP status of a GaitScope error."""
    if isinstance(exc, NotFoundError):
        return 404
    if isinstance(exc, PathNotAllowedError):
        return 403
    if isinstance(exc, UploadTooLargeError):
        return 413
    if isinstance(exc, StudyRunningError):
        return 409
    return 400


def os_error_message(exc: OSError) -> str:
    """``name: reason`` (the file's name only, not the server's folders)."""
    name = Path(str(exc.filename)).name if exc.filename else ""
    reason = (exc.strerror or type(exc).__name__).lower()
    return shorten(f"{name}: {reason}" if name else reason)


def validation_message(exc: RequestValidationError) -> str:
    """pydantic's problems as one line: ``where: what`` for the first few."""
    errors = exc.errors()
    problems = [
        f"{'.'.join(str(p) for p in e.get('loc', ()) if p != 'body') or 'request'}: "
        f"{e.get('msg', 'invalid')}"
        for e in errors[:MAX_PROBLEMS]
    ]
    more = f" (and {len(errors) - MAX_PROBLEMS} more)" if len(errors) > MAX_PROBLEMS else ""
    return shorten(f"invalid request: {'; '.join(problems)}{more}")


def validation_problems(exc: RequestValidationError) -> list[FieldProblemOut]:
    """Each refused field of the body with pydantic's message (without its "Value error, ")."""
    return [
        FieldProblemOut(
            field=[str(p) for p in e.get("loc", ()) if p != "body"],
            message=str(e.get("msg", "invalid")).removeprefix("Value error, "),
        )
        for e in exc.errors()
    ]


def install_error_handlers(app: FastAPI) -> None:
    """Answer GaitScope errors, invalid requests and OS errors with one message."""

    @app.exception_handler(GaitScopeError)
    async def user_error(_: Request, exc: GaitScopeError) -> JSONResponse:
        detail = shorten(str(exc))
        body = (
            exc.to_out().model_copy(update={"detail": detail})
            if isinstance(exc, LoadError)
            else ErrorOut(detail=detail)
        )
        return JSONResponse(body.model_dump(exclude_none=True), status_code=status_for(exc))

    @app.exception_handler(RequestValidationError)
    async def invalid_request(_: Request, exc: RequestValidationError) -> JSONResponse:
        body = ErrorOut(detail=validation_message(exc), problems=validation_problems(exc))
        return JSONResponse(body.model_dump(exclude_none=True), status_code=422)

    @app.exception_handler(OSError)
    async def os_error(_: Request, exc: OSError) -> JSONResponse:
        status = OS_ERROR_STATUS.get(exc.errno or 0, 500)
        return JSONResponse({"detail": os_error_message(exc)}, status_code=status)
