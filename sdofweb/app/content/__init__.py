"""What the app says: the guided tour, the exercises, chart captions and equations with numbers.

Pure Python and numpy: no Streamlit, no Plotly.
"""

__all__: list[str] = []  # the content is used through its modules
