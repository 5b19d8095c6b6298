"""The session-state keys the app's Streamlit pieces share (all start ``_sdofweb_``, so they never
meet a widget's key)."""

__all__ = [
    "AUTOPLAY",
    "CONFIG",
    "GUIDE_SEEN",
    "IGNORED",
    "LAST_PAGE",
    "NARROW",
    "NOTICE",
    "PAGE",
    "PAGE_TITLE",
    "PAGE_USES",
    "READY",
    "SIDEBAR_STALE",
    "WRITTEN",
]

CONFIG = "_sdofweb_config"  # the configuration the sidebar shows, read once per run
READY = "_sdofweb_ready"  # the URL has been read into the sidebar
IGNORED = "_sdofweb_ignored"  # the link's values that were ignored, to say so once
NOTICE = "_sdofweb_notice"  # a note for the top of the page, shown once
WRITTEN = "_sdofweb_written"  # the query the sidebar last wrote into the URL
GUIDE_SEEN = "_sdofweb_guide_seen"
LAST_PAGE = "_sdofweb_last_page"
PAGE = "_sdofweb_page"  # the URL path of the page shown (for the names of downloads)
PAGE_TITLE = "_sdofweb_page_title"  # its heading (for the titles of exported figures)
PAGE_USES = "_sdofweb_page_uses"  # the sidebar controls it uses
SIDEBAR_STALE = "_sdofweb_sidebar_stale"
AUTOPLAY = "_sdofweb_autoplay"  # the animation plays from the x0 just set by pointing (a token)
NARROW = "_sdofweb_narrow"  # the animation charts measured narrower than a phone's (a bool)
