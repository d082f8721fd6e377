openapi: 3.1.0
info:
  title: lscnn
  summary: Learned intrinsic shape descriptors and correspondence (LSCNN, SGP 2015)
  version: 0.1.0
paths:
  /descriptors:
    post:
      summary: Dense descriptors of one shape ([N, Q]; JSON or .npy)
      operationId: descriptors_descriptors_post
      parameters:
      - name: accept
        in: header
        required: false
        schema:
          anyOf:
          - type: string
          - type: 'null'
          title: Accept
      requestBody:
        content:
          multipart/form-data:
            schema:
              $ref: '#/components/schemas/Body_descriptors_descriptors_post'
      responses:
        '200':
          description: Successful Response
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/DescriptorsOut'
            application/x-npy:
              schema:
                type: string
                format: binary
        '400':
          description: missing or conflicting inputs
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '404':
          description: unknown shape id
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '413':
          description: upload or vertex count over the limit
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '422':
          description: bad file, degenerate shape, unknown model, ...
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '503':
          description: overloaded or timed out; see Retry-After
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '408':
          description: the request body stalled
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '401':
          description: missing or wrong X-API-Key (only when a key is configured)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
      security:
      - ApiKeyHeader: []
  /similarity:
    post:
      summary: Descriptor distance from given vertices to every vertex (JSON, .npy
        or PLY)
      operationId: similarity_similarity_post
      parameters:
      - name: accept
        in: header
        required: false
        schema:
          anyOf:
          - type: string
          - type: 'null'
          title: Accept
      requestBody:
        required: true
        content:
          multipart/form-data:
            schema:
              $ref: '#/components/schemas/Body_similarity_similarity_post'
      responses:
        '200':
          description: Successful Response
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/SimilarityOut'
            application/x-npy:
              schema:
                type: string
                format: binary
            application/ply: {}
        '400':
          description: missing or conflicting inputs
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '404':
          description: unknown shape id
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '413':
          description: upload or vertex count over the limit
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '422':
          description: bad file, degenerate shape, unknown model, ...
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '503':
          description: overloaded or timed out; see Retry-After
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '408':
          description: the request body stalled
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '401':
          description: missing or wrong X-API-Key (only when a key is configured)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
      security:
      - ApiKeyHeader: []
  /correspond:
    post:
      summary: Dense correspondence source -> target (nearest neighbour or functional
        map)
      operationId: correspond_correspond_post
      parameters:
      - name: accept
        in: header
        required: false
        schema:
          anyOf:
          - type: string
          - type: 'null'
          title: Accept
      requestBody:
        content:
          multipart/form-data:
            schema:
              $ref: '#/components/schemas/Body_correspond_correspond_post'
      responses:
        '200':
          description: Successful Response
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/CorrespondOut'
            application/x-npy:
              schema:
                type: string
                format: binary
        '400':
          description: missing or conflicting inputs
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '404':
          description: unknown shape id
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '413':
          description: upload or vertex count over the limit
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '422':
          description: bad file, degenerate shape, unknown model, ...
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '503':
          description: overloaded or timed out; see Retry-After
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '408':
          description: the request body stalled
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '401':
          description: missing or wrong X-API-Key (only when a key is configured)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
      security:
      - ApiKeyHeader: []
  /shapes:
    post:
      summary: Store an upload; returns its content-hash id
      operationId: put_shape_shapes_post
      requestBody:
        content:
          multipart/form-data:
            schema:
              $ref: '#/components/schemas/Body_put_shape_shapes_post'
        required: true
      responses:
        '201':
          description: Successful Response
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ShapeOut'
        '400':
          description: missing or conflicting inputs
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '404':
          description: unknown shape id
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '413':
          description: upload or vertex count over the limit
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '422':
          description: bad file, degenerate shape, unknown model, ...
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '503':
          description: overloaded or timed out; see Retry-After
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '408':
          description: the request body stalled
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '401':
          description: missing or wrong X-API-Key (only when a key is configured)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
      security:
      - ApiKeyHeader: []
  /shapes/{shape_id}:
    get:
      summary: Get Shape
      operationId: get_shape_shapes__shape_id__get
      parameters:
      - name: shape_id
        in: path
        required: true
        schema:
          type: string
          title: Shape Id
      responses:
        '200':
          description: Successful Response
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ShapeOut'
        '400':
          description: missing or conflicting inputs
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '404':
          description: unknown shape id
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '413':
          description: upload or vertex count over the limit
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '422':
          description: bad file, degenerate shape, unknown model, ...
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '503':
          description: overloaded or timed out; see Retry-After
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '401':
          description: missing or wrong X-API-Key (only when a key is configured)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
      security:
      - ApiKeyHeader: []
    delete:
      summary: Delete Shape
      operationId: delete_shape_shapes__shape_id__delete
      parameters:
      - name: shape_id
        in: path
        required: true
        schema:
          type: string
          title: Shape Id
      responses:
        '204':
          description: Successful Response
        '400':
          description: missing or conflicting inputs
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '404':
          description: unknown shape id
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '413':
          description: upload or vertex count over the limit
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '422':
          description: bad file, degenerate shape, unknown model, ...
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '503':
          description: overloaded or timed out; see Retry-After
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '401':
          description: missing or wrong X-API-Key (only when a key is configured)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
      security:
      - ApiKeyHeader: []
  /models:
    get:
      summary: Models
      operationId: models_models_get
      responses:
        '200':
          description: Successful Response
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ModelsOut'
        '401':
          description: missing or wrong X-API-Key (only when a key is configured)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
      security:
      - ApiKeyHeader: []
  /healthz:
    get:
      summary: Healthz
      operationId: healthz_healthz_get
      responses:
        '200':
          description: Successful Response
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Health'
  /readyz:
    get:
      summary: Readyz
      operationId: readyz_readyz_get
      responses:
        '200':
          description: Successful Response
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Health'
        '503':
          description: Service Unavailable
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/Health'
  /metrics:
    get:
      summary: Metrics
      operationId: metrics_metrics_get
      responses:
        '200':
          description: Successful Response
          content:
            text/plain:
              schema:
                type: string
        '401':
          description: missing or wrong X-API-Key (only when a key is configured)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
      security:
      - ApiKeyHeader: []
  /shapes/{shape_id}/geometry:
    get:
      summary: Vertices and faces of a stored shape, exactly as the server indexes
        them
      operationId: geometry_shapes__shape_id__geometry_get
      parameters:
      - name: shape_id
        in: path
        required: true
        schema:
          type: string
          title: Shape Id
      responses:
        '200':
          description: Successful Response
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/GeometryOut'
        '404':
          description: unknown shape id
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
        '422':
          description: Validation Error
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/HTTPValidationError'
        '401':
          description: missing or wrong X-API-Key (only when a key is configured)
          content:
            application/json:
              schema:
                $ref: '#/components/schemas/ErrorBody'
      security:
      - ApiKeyHeader: []
components:
  schemas:
    Body_correspond_correspond_post:
      properties:
        source:
          anyOf:
          - type: string
            format: binary
            contentMediaType: application/octet-stream
          - type: 'null'
          title: Source
          description: mesh or point cloud file
        target:
          anyOf:
          - type: string
            format: binary
            contentMediaType: application/octet-stream
          - type: 'null'
          title: Target
          description: mesh or point cloud file
        source_id:
          anyOf:
          - type: string
          - type: 'null'
          title: Source Id
          description: id from POST /shapes instead of a file
        target_id:
          anyOf:
          - type: string
          - type: 'null'
          title: Target Id
          description: id from POST /shapes instead of a file
        model:
          anyOf:
          - type: string
          - type: 'null'
          title: Model
          description: 'registered model, or auto (the default): the best one for
            the input'
        method:
          type: string
          title: Method
          description: nn or fmap
          default: fmap
        source_format:
          anyOf:
          - type: string
          - type: 'null'
          title: Source Format
          description: one of ('off', 'ply', 'obj', 'stl', 'glb', 'gltf', 'xyz');
            sniffed if absent
        target_format:
          anyOf:
          - type: string
          - type: 'null'
          title: Target Format
          description: one of ('off', 'ply', 'obj', 'stl', 'glb', 'gltf', 'xyz');
            sniffed if absent
      type: object
      title: Body_correspond_correspond_post
    Body_descriptors_descriptors_post:
      properties:
        file:
          anyOf:
          - type: string
            format: binary
            contentMediaType: application/octet-stream
          - type: 'null'
          title: File
          description: mesh or point cloud file
        shape_id:
          anyOf:
          - type: string
          - type: 'null'
          title: Shape Id
          description: id from POST /shapes instead of a file
        model:
          anyOf:
          - type: string
          - type: 'null'
          title: Model
          description: 'registered model, or auto (the default): the best one for
            the input'
        format:
          anyOf:
          - type: string
          - type: 'null'
          title: Format
          description: one of ('off', 'ply', 'obj', 'stl', 'glb', 'gltf', 'xyz');
            sniffed if absent
      type: object
      title: Body_descriptors_descriptors_post
    Body_put_shape_shapes_post:
      properties:
        file:
          type: string
          format: binary
          contentMediaType: application/octet-stream
          title: File
          description: mesh or point cloud file
        format:
          anyOf:
          - type: string
          - type: 'null'
          title: Format
          description: one of ('off', 'ply', 'obj', 'stl', 'glb', 'gltf', 'xyz');
            sniffed if absent
      type: object
      required:
      - file
      title: Body_put_shape_shapes_post
    Body_similarity_similarity_post:
      properties:
        vertex:
          items:
            type: integer
          type: array
          title: Vertex
          description: one or more vertex indices
        file:
          anyOf:
          - type: string
            format: binary
            contentMediaType: application/octet-stream
          - type: 'null'
          title: File
          description: mesh or point cloud file
        shape_id:
          anyOf:
          - type: string
          - type: 'null'
          title: Shape Id
          description: id from POST /shapes instead of a file
        model:
          anyOf:
          - type: string
          - type: 'null'
          title: Model
          description: 'registered model, or auto (the default): the best one for
            the input'
        format:
          anyOf:
          - type: string
          - type: 'null'
          title: Format
          description: one of ('off', 'ply', 'obj', 'stl', 'glb', 'gltf', 'xyz');
            sniffed if absent
      type: object
      required:
      - vertex
      title: Body_similarity_similarity_post
    CorrespondOut:
      properties:
        model:
          type: string
          title: Model
          description: the model used (what auto resolved to)
        method:
          type: string
          title: Method
        init:
          type: string
          title: Init
          description: 'nn: descriptors; fmap: the initialisation whose refined map
            won (model+wks, model+wks@20, wks, model, wks@20 or model@20: descriptors
            and WKS bands fitted on 30 or 20 eigenpairs, the WKS bands alone, or the
            descriptors alone; @20: on 20 eigenpairs)'
        repaired:
          type: number
          title: Repaired
          description: 'fmap: share of the source''s area matched again by the landmark
            repair, which runs where no initialisation''s map was accepted (0: it
            did not run or changed nothing; always 0 for nn)'
          default: 0.0
        slope:
          type: number
          title: Slope
          description: 'fmap: the spectral slope of the map''s functional map, 1 between
            complete shapes; below 0.95 the source was matched as a part of the target
            (a partial scan) by a rectangular ZoomOut of that slope, which is about
            the share of the target''s area the source covers (biased towards 1);
            above its inverse, with reversed, the target was matched as a part of
            the source; 1 for nn'
          default: 1.0
        reversed:
          type: boolean
          title: Reversed
          description: 'fmap: the target was matched as a part of the source (a partial
            scan sent as the target): the map was found from the target to the source,
            as a part''s, and inverted, each source vertex taking the target vertex
            whose image lies nearest to it; init and repaired (then a share of the
            target''s area) are that match''s'
          default: false
        share:
          type: number
          title: Share
          description: 'fmap: below 1, the source was matched a second time as a part
            covering this share of the target''s area (read from the first map), its
            WKS bands at the target''s scale, and that map was returned; 1 otherwise
            and for nn'
          default: 1.0
        cropped:
          type: number
          title: Cropped
          description: 'fmap: below 1, the source was a part of the target and the
            map was matched again onto the region of the target the map before it
            landed on, cut out as a shape of its own covering this share of the target''s
            area (init and repaired are that match''s); 1 otherwise and for nn'
          default: 1.0
        source_id:
          type: string
          title: Source Id
        target_id:
          type: string
          title: Target Id
        n_source:
          type: integer
          title: N Source
        n_target:
          type: integer
          title: N Target
        source_computed_on:
          type: integer
          title: Source Computed On
          description: see DescriptorsOut.computed_on
        target_computed_on:
          type: integer
          title: Target Computed On
          description: see DescriptorsOut.computed_on
        source_working_copy:
          items:
            type: string
          type: array
          title: Source Working Copy
          description: 'see DescriptorsOut.working_copy. fmap with a point cloud:
            the pair is matched with the clouds triangulated and again as bare points
            (their own point-cloud Laplacian, with the cloud model auto stands for,
            where the model serves clouds), and the map of lower functional-map energy
            in the bare points'' eigenbases is returned (a map that keeps left and
            right before a mirror image); a cloud without triangulated here was matched
            as bare points'
        target_working_copy:
          items:
            type: string
          type: array
          title: Target Working Copy
          description: see source_working_copy
        map:
          items:
            type: integer
          type: array
          title: Map
          description: 'map[i]: target vertex matched to source vertex i'
        distance:
          items:
            type: number
          type: array
          title: Distance
          description: descriptor distance of each matched pair
      type: object
      required:
      - model
      - method
      - init
      - source_id
      - target_id
      - n_source
      - n_target
      - source_computed_on
      - target_computed_on
      - source_working_copy
      - target_working_copy
      - map
      - distance
      title: CorrespondOut
    DescriptorsOut:
      properties:
        model:
          type: string
          title: Model
        shape_id:
          type: string
          title: Shape Id
        n_vertices:
          type: integer
          title: N Vertices
        computed_on:
          type: integer
          title: Computed On
          description: 'vertices of the shape the spectrum was computed on: n_vertices,
            or a simplified proxy''s for shapes above LSCNN_PROXY_ABOVE vertices'
        working_copy:
          items:
            type: string
          type: array
          title: Working Copy
          description: 'what the working copy the spectrum was computed on did to
            the shape (welded, triangulated, bridged, largest_component, winding_repaired,
            holes_filled); empty: the shape as sent. The descriptors are always one
            row per vertex sent'
        dim:
          type: integer
          title: Dim
        descriptors:
          items:
            items:
              type: number
            type: array
          type: array
          title: Descriptors
          description: '[N, Q] float32 values'
      type: object
      required:
      - model
      - shape_id
      - n_vertices
      - computed_on
      - dim
      - descriptors
      title: DescriptorsOut
    ErrorBody:
      properties:
        error:
          type: string
          title: Error
          description: machine-readable code, e.g. too_many_vertices
        detail:
          type: string
          title: Detail
          description: what was expected and what was found
      type: object
      required:
      - error
      - detail
      title: ErrorBody
    GeometryOut:
      properties:
        shape_id:
          type: string
          title: Shape Id
        n_vertices:
          type: integer
          title: N Vertices
        n_faces:
          type: integer
          title: N Faces
        is_point_cloud:
          type: boolean
          title: Is Point Cloud
        vertices:
          items:
            items:
              type: number
            type: array
          type: array
          title: Vertices
          description: '[N, 3] coordinates, in the server''s order'
        faces:
          items:
            items:
              type: integer
            type: array
          type: array
          title: Faces
          description: '[F, 3] 0-based vertex indices; [] for a cloud'
      type: object
      required:
      - shape_id
      - n_vertices
      - n_faces
      - is_point_cloud
      - vertices
      - faces
      title: GeometryOut
    HTTPValidationError:
      properties:
        detail:
          items:
            $ref: '#/components/schemas/ValidationError'
          type: array
          title: Detail
      type: object
      title: HTTPValidationError
    Health:
      properties:
        status:
          type: string
          title: Status
        models:
          items:
            type: string
          type: array
          title: Models
          default: []
      type: object
      required:
      - status
      title: Health
    ModelOut:
      properties:
        name:
          type: string
          title: Name
        kind:
          type: string
          title: Kind
        dim:
          type: integer
          title: Dim
        k:
          type: integer
          title: K
        point_clouds:
          type: boolean
          title: Point Clouds
          description: serves point clouds (no orientation channels)
        auto_for:
          items:
            type: string
          type: array
          title: Auto For
          description: 'where model=auto picks it: task/input pairs such as fmap/mesh,
            nn/cloud'
        default:
          type: boolean
          title: Default
        metadata:
          additionalProperties: true
          type: object
          title: Metadata
      type: object
      required:
      - name
      - kind
      - dim
      - k
      - point_clouds
      - default
      - metadata
      title: ModelOut
    ModelsOut:
      properties:
        default:
          type: string
          title: Default
        models:
          items:
            $ref: '#/components/schemas/ModelOut'
          type: array
          title: Models
      type: object
      required:
      - default
      - models
      title: ModelsOut
    ShapeOut:
      properties:
        shape_id:
          type: string
          title: Shape Id
        n_vertices:
          type: integer
          title: N Vertices
        n_faces:
          type: integer
          title: N Faces
        is_point_cloud:
          type: boolean
          title: Is Point Cloud
      type: object
      required:
      - shape_id
      - n_vertices
      - n_faces
      - is_point_cloud
      title: ShapeOut
    SimilarityOut:
      properties:
        model:
          type: string
          title: Model
        shape_id:
          type: string
          title: Shape Id
        n_vertices:
          type: integer
          title: N Vertices
        vertex:
          items:
            type: integer
          type: array
          title: Vertex
        distance:
          items:
            items:
              type: number
            type: array
          type: array
          title: Distance
          description: 'distance[j][i]: descriptor distance from vertex[j] to vertex
            i'
      type: object
      required:
      - model
      - shape_id
      - n_vertices
      - vertex
      - distance
      title: SimilarityOut
    ValidationError:
      properties:
        loc:
          items:
            anyOf:
            - type: string
            - type: integer
          type: array
          title: Location
        msg:
          type: string
          title: Message
        type:
          type: string
          title: Error Type
        input:
          title: Input
        ctx:
          type: object
          title: Context
      type: object
      required:
      - loc
      - msg
      - type
      title: ValidationError
  securitySchemes:
    ApiKeyHeader:
      type: apiKey
      in: header
      name: X-API-Key
      description: Required only when the server sets LSCNN_API_KEY (off by default);
        /healthz, /readyz and the viewer page never need it.
