"""``python -m sdofweb.app.classroom``: print the teacher key of the class database."""

from sdofweb.app.classroom import main

if __name__ == "__main__":
    raise SystemExit(main())
