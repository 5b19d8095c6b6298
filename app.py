"""sdofweb: the Streamlit entry point (`streamlit run app.py`).

The navigation and the shared sidebar are drawn here, before the page runs, so the sidebar's
widgets keep their values across pages. The pages are the files in ``pages/``, listed in
:data:`sdofweb.app.ui.shell.PAGES`.
"""

from sdofweb.app.ui import shell

shell.run()
