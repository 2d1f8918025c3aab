"""Vision: faces (dlib detection, 128-d embeddings, a face store of friends) and objects (an
ImageNet classifier run by OpenCV's DNN module, mapped to the brain's classes through WordNet).

Needs the ``vision`` extra (``pip install 'leolani[vision]'``). Modules:

- `media`: reading images, videos and directories, with clear errors for bad input;
- `faces`: the face detectors (a registry) and the face encoder;
- `face_store`: recognition by nearest neighbour with an "unknown" threshold, kept in the brain;
- `objects`: the object classifiers (a registry) and what brain class a label falls under;
- `tracking`: one track per physical face or object across the frames of a video;
- `perception`: a picture or a video in, the people and objects in it out;
- `viewing`: files and directories perceived, everything read before anything is stored;
- `annotate`: boxes and labels drawn onto the picture or the video;
- `eyes`: perception as the port's events, and the sink that enrols a face on `LearnName`;
- `record`: what was perceived, stored in the brain as observations.
"""
