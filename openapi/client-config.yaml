# openapi-python-client settings of the generated client (openapi/generate_client.py).
project_name_override: bha-client
package_name_override: bha_client
# Literal["queued", ...] for the job statuses, not one Enum class per place they appear.
literal_enums: true
# No hooks: openapi/generate_client.py formats with this venv's ruff (not whatever is on PATH).
post_hooks: []
# POST /v1/cases/import takes the WITSML XML itself: the client sends it as bytes (a File).
content_type_overrides:
  application/xml: application/octet-stream
