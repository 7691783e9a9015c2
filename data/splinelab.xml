<?xml version="1.0" encoding="UTF-8"?>
<!-- The shared MIME type of splinelab documents: JSON whose first key is the format version, "splinelab": 1. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-splinelab+json">
    <comment>splinelab document</comment>
    <sub-class-of type="application/json"/>
    <icon name="splinelab"/>
    <glob pattern="*.splinelab.json" weight="60"/>
    <!-- The program writes the version key first ({\n  "splinelab": 1); other writers may indent it further. -->
    <magic priority="80">
      <match type="string" value="&quot;splinelab&quot;:" offset="0:256"/>
    </magic>
  </mime-type>
</mime-info>
