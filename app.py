"""sdofweb: the Streamlit entry point (`streamlit run app.py`).

Every session runs this file as its script (``__name__ == "__main__"``): the navigation and the
shared sidebar are drawn here, before the page runs, so the sidebar's widgets keep their values
across pages. The pages are the files in ``pages/``, listed in :data:`sdofweb.app.ui.shell.PAGES`.

``streamlit run app.py`` first imports this file as a module, finds ``app`` and serves it: the
same script behind :mod:`sdofweb.app.ui.server`'s gate, with no lookup of the machine's public
address and uploads kept off the disk (so the plain command is safe for a class, with no
variable or flag).
"""

import streamlit as st

if __name__ == "__main__":
    from sdofweb.app.ui import shell

    shell.run()
else:
    from sdofweb.app.ui import server

    server.never_look_up_public_address()
    server.keep_uploads_in_memory()
    server.print_addresses()
    app = st.App(__file__, middleware=server.middleware())
