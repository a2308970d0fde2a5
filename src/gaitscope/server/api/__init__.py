"""The ``/api`` routers, one per resource."""
