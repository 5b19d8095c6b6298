"""What the app says: the guided tour, the exercises, chart captions and equations with numbers.

Pure Python and numpy: no Streamlit, no Plotly. The content is used through its modules; the
reading of a typed answer (private ``_reading``) is re-exported here for the class store, which
judges tries as the Exercises page does.
"""

from sdofweb.app.content._reading import read_answer

__all__ = ["read_answer"]
