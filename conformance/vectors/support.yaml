# supports(pod_code, order) cases read directly off the document, not off the spec:
# the rule above Appendix 8 ("Commands not listed in the table are supported by
# all models") and cells whose glyph is unambiguous in the OCR (the thermometry
# rows of tables 3 and 4: lowercase 'o' = filled on the (T) models, 'O' = open).
cases:
  - {pod: 41, order: 0x20, supported: true, why: "shutter is not listed: every model (D-90AI)"}
  - {pod: 0, order: 0x00, supported: true, why: "null is not listed: every model (Z-6A)"}
  - {pod: 200, order: 0x11, supported: true, why: "head lock is not listed: every model, even an unknown code"}
  - {pod: 53, order: 0x30, supported: true, why: "table 3, Area temp., D-125AI(T): 'o'"}
  - {pod: 57, order: 0x30, supported: false, why: "table 3, Area temp., D-125AI(V): 'O'"}
  - {pod: 58, order: 0x31, supported: true, why: "table 3, Temp. alert, Z-9B_V4(T): 'o'"}
  - {pod: 59, order: 0x32, supported: false, why: "table 3, Isotherm, Z-9B_V4(V): 'O'"}
  - {pod: 61, order: 0x33, supported: true, why: "table 4, Spot temp., D-90Pro(T): 'o'"}
  - {pod: 62, order: 0x33, supported: false, why: "table 4, Spot temp., D-90Pro(V): 'O'"}
  - {pod: 60, order: 0x30, supported: false, why: "table 4, Area temp., D-90Pro(VA): 'O'"}
  - {pod: 0, order: 0x30, supported: false, why: "table 1, Area temp., Z-6A: 'O'"}
  - {pod: 0, order: 0x06, supported: false, why: "table 1, OSD coord., Z-6A: 'O'"}
  - {pod: 0, order: 0x26, supported: true, why: "table 1, Focus, Z-6A: 'o'"}
  - {pod: 31, order: 0x80, supported: true, why: "table 1, Lighting, Z-9B_V3: '['"}
  - {pod: 45, order: 0x33, supported: true, why: "table 2, line 3 (D-90Pro(TA), 17 cells for 18 rows): Spot temp. is '6' wherever its one lacking row is"}
  - {pod: 50, order: 0x81, supported: false, why: "table 2, line 5 (Z-1Mini, 17 cells for 18 rows): Ranging and Lighting are 'O' wherever its lacking row is"}
  - {pod: 41, order: 0x99, supported: false, why: "0x99 is no command of this revision"}
