"""``python -m sdofweb.app.classroom``: print the teacher key of the class database."""

from sdofweb.app.classroom import main

raise SystemExit(main())
