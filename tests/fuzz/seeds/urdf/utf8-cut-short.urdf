<?xml version="1.0"?>
<robot name="cut_short_utf8">
  <link name="base"/>
  <a>è</a><a>è</a><a>è</a><a>
</robot>
